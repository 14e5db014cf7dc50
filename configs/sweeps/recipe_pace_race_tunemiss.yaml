# Reliable skills: the paced arm with the race of three starts (recipe_pace_race), its constant
# tuning paying the step at the X. The step throughout (recipe_pace_miss) turned seed 1's offset
# into a robust controller but sent seeds 3 and 5, robust without it, elsewhere: it changes the
# ranking of the whole search, where early on a lucky landing counts as much as a gait that follows
# the goal. Here the search keeps the paced arm's fitness, and only the tuning of the 2 best and the
# choice among the tuned pay 1 (10 cm of distance) for a goal that does not end within 1.5 cm, so
# the last word goes to the controller that ends on the X most often. Until its last generation a
# run is the race run of the same seed. Everything else, budget included, as recipe_pace_race.
name: recipe_pace_race_tunemiss
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 50000, gp.generations: 60, cases.count: 16, task.params.pace: 0.1,
      cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3,
      gp.selection: tournament, gp.tune_top: 2, gp.tune_simulations: 6700, fitness.weights.fall: 3.0,
      gp.population: 750, gp.islands: 3, gp.migrants: 0, gp.tune_miss_weight: 1.0}
vary: gp.cull_after
values: [8]
seeds: [4, 2, 1, 3, 5]
heldout: "0.05:0.60:20"  # each finished run scored on the 20 held-out goals at once
