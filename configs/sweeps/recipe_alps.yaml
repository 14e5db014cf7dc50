# Reliable skills: an age-layered population (ALPS, Hornby 2006). Every screening so far found the
# run decided by generation 10-15 (the seed decides: a population that has converged on a goal-blind
# hop or a slow shuffle never leaves it), and a race of three full-size starts spent half the budget
# scouting (recipe_race). ALPS keeps new starts coming at a fraction of that cost: 4 layers of about
# 62, layer i holding ages up to 5 * (1, 2, 4)[i] generations (the top any age), each bred from itself
# and the layer below with 1 elite, and the bottom layer started again from random every 5
# generations, so a new start competes with its own age group until it is good enough to move up.
# Everything else as recipe_ds60k_fall (down-sampled tournament, fall weight 3, 8,000 cases of
# tuning), within the same 60,000 cases of 4 s.
name: recipe_alps
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 60000, gp.generations: 60, cases.count: 16,
      cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3,
      gp.selection: tournament, gp.tune_top: 2, gp.tune_simulations: 8000, fitness.weights.fall: 3.0,
      gp.elitism: 1, gp.age_gap: 5}
vary: gp.layers
values: [4]
seeds: [1, 2, 3, 4, 5]
