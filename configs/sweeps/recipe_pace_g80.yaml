# Reliable skills: the paced arm given generations enough to spend its budget. The paced runs
# (recipe_pace) improved until the end (the last improvement at generation 45-59) and spent a
# median 40,535 of their 50,000 cases in 60 generations. Here the same arm may run 80, so the
# cap, not the generation count, ends most runs: the same budget, more search.
name: recipe_pace_g80
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 50000, cases.count: 16, task.params.pace: 0.1,
      cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3,
      gp.selection: tournament, gp.tune_top: 2, gp.tune_simulations: 6700, fitness.weights.fall: 3.0}
vary: gp.generations
values: [80]
seeds: [2, 4, 1, 3, 5]
heldout: "0.05:0.60:20"  # each finished run scored on the 20 held-out goals at once
