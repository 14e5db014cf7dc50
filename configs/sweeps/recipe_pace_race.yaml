# Reliable skills: the paced arm (recipe_pace, 2 of 5 robust, configs/lamp_hop.yaml) with a race of
# three starts. Its runs that fail, and those of the step at the X (recipe_pace_miss), mostly never
# find a gait that follows the goal (a goal-blind hop, or a shuffle of a few centimetres whatever
# the goal), and no lever since the third screening has turned such a run; the race gave the
# goal-blind seed 4 its best result before (recipe_race: 14.7 to 4.2 cm). So each run here starts
# three islands of 250 (no migration), scores each island's best on the 8 validation goals after
# generation 8, and spends the rest on the winner's island alone. Everything else as recipe_pace,
# within the same 50,000 cases (scouting, validation and tuning included). The seeds that failed
# in recipe_pace come first.
name: recipe_pace_race
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 50000, gp.generations: 60, cases.count: 16, task.params.pace: 0.1,
      cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3,
      gp.selection: tournament, gp.tune_top: 2, gp.tune_simulations: 6700, fitness.weights.fall: 3.0,
      gp.population: 750, gp.islands: 3, gp.migrants: 0}
vary: gp.cull_after
values: [8]
seeds: [4, 2, 1, 3, 5]
heldout: "0.05:0.60:20"  # each finished run scored on the 20 held-out goals at once
