# Reliable skills: the race of recipe_pace_race, decided on each island's best on the validation
# goals over the whole race (gp.cull_by: best_so_far) instead of one champion per island at the cull.
# With 4 of 16 training goals drawn anew each generation, the validation fitness of a generation's
# best swings by 0.4 from one generation to the next (race seed 3: 1.57 in generation 7, 1.98 in
# generation 8, when the cull chose), as large as the differences between the islands. Each island's
# 3 best are validated in each of the 9 generations of the race (about 430 more cases, in the same
# 50,000). Everything else as recipe_pace_race.
name: recipe_pace_race_bsf
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 50000, gp.generations: 60, cases.count: 16, task.params.pace: 0.1,
      cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3,
      gp.selection: tournament, gp.tune_top: 2, gp.tune_simulations: 6700, fitness.weights.fall: 3.0,
      gp.population: 750, gp.islands: 3, gp.migrants: 0, gp.cull_after: 8}
vary: gp.cull_by
values: [best_so_far]
seeds: [3, 4, 2, 1, 5]
heldout: "0.05:0.60:20"  # each finished run scored on the 20 held-out goals at once
