# Reliable skills: a slower pace. Of the paced runs that miss (recipe_pace), seeds 1, 2 and 6 are
# slow rather than goal-blind: seed 1 is still moving when it is judged and stops 1.4-3.9 cm short,
# seeds 2 and 6 come short by more the farther the goal (24 cm at 57 cm for seed 6). At 0.075 m/s
# a goal beyond 22.5 cm gets goal / 0.075 s (8 s at 60 cm). The cases then average 5.70 s with the
# rest window against 4.82 s, so the cap is 42,000 cases (5,660 of them tuning): the same 240,000
# simulated seconds as recipe_pace's 50,000 cases. Everything else as recipe_pace.
name: recipe_pace075
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 42000, gp.generations: 60, cases.count: 16,
      cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3,
      gp.selection: tournament, gp.tune_top: 2, gp.tune_simulations: 5660, fitness.weights.fall: 3.0}
vary: task.params.pace
values: [0.075]
seeds: [2, 1, 4, 3, 5]
heldout: "0.05:0.60:20"  # each finished run scored on the 20 held-out goals at once
