# Reliable skills: a rhythm in the function set. The failures the screenings leave are gaits too
# slow for the far goals (the clockless arm, ALPS, the longer allotment's seeds 3 and 5) and timed
# hops blind to the goal; a controller that forbids the clock does worse (recipe_noclock). GP-97's
# function set has no periodic function, so a tree makes its rhythm from ifltz on t or from the
# state. Here sin (of radians) joins it: 20 sin(12 t) is a 2 Hz swing a tree can scale by px, and a
# faster gait is a larger constant. Everything else as recipe_ds60k_fall (down-sampled tournament,
# fall weight 3, 8,000 cases of tuning), within the same 60,000 cases of 4 s.
name: recipe_sin
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 60000, gp.generations: 60, cases.count: 16,
      cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3,
      gp.selection: tournament, gp.tune_top: 2, gp.tune_simulations: 8000, fitness.weights.fall: 3.0}
vary: gp.functions
values: [{label: sin, set: {gp.functions: ["+", "-", "*", "%", "ifltz", "sin"]}}]
seeds: [1, 2, 3, 4, 5]
