# A goal anywhere on the floor ahead: the swivel lamp hops to an X at a distance and a bearing.
# Its turntable (the swivel joint under the arms) lets it face the X; py and vy, the sideways
# offset and speed, are now sensors that matter. Fitness cases are Poisson-disk samples over the
# annulus sector [0.10, 0.40] m x [-30, 30] degrees, all 8 every generation (down-sampled subsets
# with random bearings made the best of run a matter of luck: see docs/results.md section 4); the
# best of run is chosen on validation goals it never trained on.
# Held out: luxogp evaluate RUN --goals 0.10:0.40:5@-30:30:4
name: swivel_lamp_goal_in_plane
seed: 1
character: swivel_lamp
task:
  name: goal_in_plane
  duration: 2.5
  hit_tolerance: 0.015
  rest_time: 0.5
  params:
    bearing_range: [-30, 30]
sim:
  dt: 1/240
cases:
  count: 8
  goal_range: [0.10, 0.40]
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
fitness:
  phase: sqrt
export:
  clips: [[0.30, -30], [0.30, 0], [0.30, 30]]  # distance (m), bearing (degrees)
