# Reliable skills: the levers that each helped on a part of the problem, together, as a candidate
# for the recipe. Down-sampled tournament (a stratified pool of 16 goals seen 4 at a time, the best
# of run chosen on 8 validation goals) gave the smallest held-out distances of any arm, but falls;
# constant tuning polished the near misses; the goal sensor that sees an arrival in the rest window
# lets a late controller stop on the X; a fall weighs twice GP-97's; and the phase runs on the budget
# (fitness.phase_clock: simulations), since the down-sampled runs ended at generation 37 of 60 with
# phi = 0.78, the falls never fully weighted. The tuned parameters, a 1 s rest window, 25,000
# simulated cases, gp.generations 60 so that the budget ends the run.
name: recipe_candidate
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, task.params.goal_sensor: always, gp.max_simulations: 25000, gp.generations: 60,
      cases.count: 16, cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3,
      gp.selection: tournament, gp.tune_top: 3, gp.tune_simulations: 3000, fitness.phase_clock: simulations}
vary: fitness.weights.fall
values: [2.0]
seeds: [1, 2, 3, 4, 5]
