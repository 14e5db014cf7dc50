# Reliable skills: Gaussian constant mutation. Koza's GP draws each constant once and then only
# recombines it, so a structure that hops the right way keeps the constants it was born with until
# the sep-CMA-ES tuning after the last generation; tuning was the first lever that turned a seed
# robust, and the robust controllers are feedback laws whose gains decide where the lamp stops
# (allot_seed1: 27.95 and 32.79 in a cubic on px). Here a quarter of the offspring have the constants
# of one tree moved by N(0, 0.1 * max(1, |c|)) every generation, so the gains are refined while the
# structure spreads. Everything else as recipe_ds60k_fall (down-sampled tournament, fall weight 3,
# 8,000 cases of tuning), within the same 60,000 cases of 4 s.
name: recipe_constmut
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 60000, gp.generations: 60, cases.count: 16,
      cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3,
      gp.selection: tournament, gp.tune_top: 2, gp.tune_simulations: 8000, fitness.weights.fall: 3.0,
      gp.constant_sigma: 0.1}
vary: gp.constant_mutation_rate
values: [0.25]
seeds: [1, 2, 3, 4, 5]
