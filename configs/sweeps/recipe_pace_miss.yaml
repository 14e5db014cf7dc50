# Reliable skills: a step at the X. Of the paced runs that miss, several follow the goal and stop
# just short of it: recipe_pace's seed 1 ends 1.4-3.9 cm short of every goal (12 of the 20 held-out
# goals between 1.5 and 2.5 cm), recipe_pace075's seed 4 2.6-2.7 cm short of nearly all. The main
# goal barely tells 2.7 cm from 0 (0.27 of a distance unit) while the target counts only the goals
# that end within 1.5 cm. Here a case that does not end within 1.5 cm pays 1 more (10 cm of
# distance), so stopping on the X pays. Everything else as recipe_pace.
name: recipe_pace_miss
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 50000, gp.generations: 60, cases.count: 16, task.params.pace: 0.1,
      cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3,
      gp.selection: tournament, gp.tune_top: 2, gp.tune_simulations: 6700, fitness.weights.fall: 3.0}
vary: fitness.miss_weight
values: [1.0]
seeds: [1, 4, 2, 3, 5]
heldout: "0.05:0.60:20"  # each finished run scored on the 20 held-out goals at once
