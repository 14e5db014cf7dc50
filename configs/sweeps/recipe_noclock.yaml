# Reliable skills: controllers without a clock. Of the five robust controllers so far, three read
# the time terminal t not at all or only as (ifltz t a b), which is always b (race_seed1,
# fall3_seed1) or as a constant offset; the failing ones are often timed, goal-blind hops (the
# race's seed 3: one 28 cm hop whatever the goal). Without t a tree is a feedback law on the
# figure's state and the goal: its motion must come from px, the angles, the floor force and the
# velocities, and it comes to rest where that law has its fixed point. Everything else as
# recipe_ds60k_fall (down-sampled tournament, fall weight 3, 8,000 cases of tuning), same budget.
name: recipe_noclock
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 60000, gp.generations: 60, cases.count: 16,
      cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3,
      gp.selection: tournament, gp.tune_top: 2, gp.tune_simulations: 8000, fitness.weights.fall: 3.0}
vary: gp.exclude_terminals
values:
  - {label: no_clock, set: {gp.exclude_terminals: [t]}}
seeds: [1, 2, 3, 4, 5]
