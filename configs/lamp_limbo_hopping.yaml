# Limbo re-derived from a skill that hops (issue: hops an animator would keep, item 5): configs/lamp_limbo.yaml
# started from the hop recipe's seed 1 (docs/results/hop_recipe_seed1.sexp) instead of the straight hop that
# buzzes, on MuJoCo, with the recipe's pace and rest window. Nothing in limbo's fitness asks for flight:
# whether the result still hops is measured (luxogp evaluate), not asked for.
name: lamp_limbo_hopping
seed: 1
character: lamp
task:
  name: limbo
  duration: 3.0
  hit_tolerance: 0.015
  rest_time: 1.0
  params:
    pace: 0.1               # the hop recipe's: a goal beyond 0.3 m gets goal / 0.1 s
    pole_distance: 0.18
    height_range: [0.24, 0.32]
    contact_links: [head]
sim:
  backend: mujoco
  dt: 1/240
cases:
  count: 12
  goal_range: [0.35, 0.55]
  subset: 4
  validation: 8
  validate_top: 3
gp:
  population: 250
  generations: 40
  max_simulations: 40000
  selection: tournament
  tournament_size: 6
  crossover_rate: 0.8
  tune_top: 2
  tune_simulations: 4000
  functions: ["+", "-", "*", "%", "ifltz", "sin"]
  start_from: [../docs/results/hop_recipe_seed1.sexp]
fitness:
  phase: sqrt
  weights: {fall: 3.0}
export:
  clips: [[0.40, 0.24], [0.45, 0.28], [0.50, 0.32]]  # goal distance (m), pole height (m)
