# Reliable skills: recipe_ds60k with falls weighed as what they are. At a Table-1 run's cost the
# down-sampled tournament lands within 1.5 cm of half the held-out goals, but its best controllers
# get there by falling (seed 1: 20 falls in 20, 2.5 cm mean error): at GP-97's weight of 1 a fall
# costs what 10 cm of distance costs, so a lunge that lands on the X beats any standing hop that
# ends 10 cm off. Here a fall weighs 3 (30 cm), everything else as recipe_ds60k.
name: recipe_ds60k_fall
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 60000, gp.generations: 60, cases.count: 16,
      cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3,
      gp.selection: tournament, gp.tune_top: 2, gp.tune_simulations: 8000}
vary: fitness.weights.fall
values: [3.0]
seeds: [1, 2, 3, 4, 5]
