# Reliable skills: an allotment that grows with the goal's distance. The runs that miss converge on a
# feedback law on px that stops on the X at about 0.1 m/s, so it runs out of the 3 s allotment beyond
# about 34 cm (of 4.5 s beyond about 40 cm: recipe_allot). Here a case whose goal lies beyond
# 3 s x 0.1 m/s gets goal / 0.1 s (6 s at 60 cm), so a far goal asks for no faster a gait than a near
# one. Its cases average 4.82 s with the rest window against 4 s, so the budget is 50,000 cases
# (6,700 of them tuning): the same 240,000 simulated seconds as the 60,000 cases of 4 s of
# recipe_ds60k_fall, whose settings it otherwise keeps (down-sampled tournament, fall weight 3).
# Seed 1 is robust without the lever, so the seeds that fail run first.
name: recipe_pace
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 50000, gp.generations: 60, cases.count: 16,
      cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3,
      gp.selection: tournament, gp.tune_top: 2, gp.tune_simulations: 6700, fitness.weights.fall: 3.0}
vary: task.params.pace
values: [0.1]
seeds: [2, 3, 4, 5, 1]
heldout: "0.05:0.60:20"  # each finished run scored on the 20 held-out goals at once
