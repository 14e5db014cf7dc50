# Reliable skills: subtree mutation in the paced arm. The paced runs that miss end with populations
# converged on controllers that do not follow the goal (seed 4 barely moves from generation 5 on;
# 46-64 % of the final population distinct), and GP-97's operators are crossover and reproduction
# alone. Here a share of the offspring also get a new random subtree in one tree (Koza's subtree
# mutation), the usual source of new material once crossover has little left to recombine.
# Everything else as recipe_pace.
name: recipe_pace_mut
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 50000, gp.generations: 60, cases.count: 16, task.params.pace: 0.1,
      cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3,
      gp.selection: tournament, gp.tune_top: 2, gp.tune_simulations: 6700, fitness.weights.fall: 3.0}
vary: gp.mutation_rate
values: [0.1]
seeds: [2, 4, 1, 3, 5]
heldout: "0.05:0.60:20"  # each finished run scored on the 20 held-out goals at once
