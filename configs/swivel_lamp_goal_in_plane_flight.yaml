# The goal in the plane in hops (issue: hops an animator would keep, item 5): configs/
# swivel_lamp_goal_in_plane_hopping.yaml (the swivel lamp, started from the hop recipe's seed 1) with
# hop_flight's two flight terms added to the task's own (task.terms), so that turning towards the X
# cannot trade the hops for a buzz.
name: swivel_lamp_goal_in_plane_flight
seed: 1
character: swivel_lamp
task:
  name: goal_in_plane
  duration: 3.0
  hit_tolerance: 0.015
  rest_time: 1.0
  params:
    pace: 0.1               # the hop recipe's
    bearing_range: [-60, 60]
  terms: [chatter, shuffle]   # hop_flight's flight terms, added to the task's own
sim:
  backend: mujoco
  dt: 1/240
cases:
  count: 10
  goal_range: [0.10, 0.50]
  validation: 8
  validate_top: 3
gp:
  population: 250
  generations: 30
  max_simulations: 55000
  selection: tournament
  tournament_size: 6
  crossover_rate: 0.8
  tune_top: 2
  tune_simulations: 3000
  functions: ["+", "-", "*", "%", "ifltz", "sin"]
  start_from: [../docs/results/hop_recipe_seed1.sexp]
  start_share: 0.1
fitness:
  phase: sqrt
  weights: {fall: 3.0}     # as the straight hop was evolved with
export:
  clips: [[0.30, -45], [0.30, 0], [0.30, 45]]  # distance (m), bearing (degrees)
