# Reliable skills: a longer allotment. With a fall weighing 3 the falls are gone, and what is left
# on the seeds that fail is a feedback law that shuffles toward the goal too slowly (the race's
# seed 2, both clockless seeds: within 1 cm of the near goals, further short the further the goal,
# still moving when the case ends) or a goal-blind hop. Here each case gives the lamp 4.5 s
# instead of 3 (then the 1 s rest window), everything else as recipe_ds60k_fall. The budget is
# counted in simulated time: 38,800 cases of 5.5 s is the 213,400 s that 53,350 cases of 4 s are
# (a median Table-1 run simulates 213,768 s), with 5,000 of them for tuning.
name: recipe_allot
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 38800, gp.generations: 60, cases.count: 16,
      cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3,
      gp.selection: tournament, gp.tune_top: 2, gp.tune_simulations: 5000, fitness.weights.fall: 3.0}
vary: task.duration
values: [4.5]
seeds: [1, 2, 3, 4, 5]
