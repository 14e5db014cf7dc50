# Reliable skills: constant mutation with the longer allotment. The constant-mutation arm's seed 1
# (recipe_constmut) is a feedback law that stops within 8 mm of every goal up to 34 cm and runs out
# of its 3 s beyond: replayed with 4.5 s, untrained, it comes to 2.4 cm with 14 of 20 goals on the X.
# So this arm is recipe_constmut with recipe_allot's case: 4.5 s and the 1 s rest window, within the
# same simulated time (38,800 cases of 5.5 s = 213,400 s, at most a median Table-1 run's 213,768 s;
# 5,000 of them for tuning).
name: recipe_constmut_allot
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, task.duration: 4.5, gp.max_simulations: 38800, gp.generations: 60,
      cases.count: 16, cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3,
      gp.selection: tournament, gp.tune_top: 2, gp.tune_simulations: 5000, fitness.weights.fall: 3.0,
      gp.constant_sigma: 0.1}
vary: gp.constant_mutation_rate
values: [0.25]
seeds: [1, 2, 3, 4, 5]
