# A goal anywhere on the floor ahead: the swivel lamp hops to an X at a distance and a bearing.
# Its turntable (the swivel joint under the arms) lets it face the X; py and vy, the sideways
# offset and speed, are now sensors that matter. Fitness cases are Poisson-disk samples over the
# annulus sector [0.10, 0.50] m x [-60, 60] degrees, all 10 every generation; the best of run is
# chosen on validation goals it never trained on.
# The run starts from a skill: the lamp's robust straight hop (docs/results/fall3_seed1.sexp) seeds
# a tenth of the first generation, its trees on the joints of the same name (the swivel lamp has
# the lamp's j0-j2 above its turntable), each copy with a random swivel tree. Three attempts from
# scratch stopped 16-22 cm off (docs/results.md section 4); the straight hop with the swivel set
# to face the X by hand is 8.2 cm off over this sector (it falls at 60 degrees to the left).
# Held out: luxogp evaluate RUN --goals 0.10:0.50:5@-60:60:4
name: swivel_lamp_goal_in_plane
seed: 1
character: swivel_lamp
task:
  name: goal_in_plane
  duration: 3.0            # the straight hop's allotment and rest window
  hit_tolerance: 0.015
  rest_time: 1.0
  params:
    bearing_range: [-60, 60]
sim:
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
  start_from: [../docs/results/fall3_seed1.sexp]
  start_share: 0.1
fitness:
  phase: sqrt
  weights: {fall: 3.0}     # as the straight hop was evolved with
export:
  clips: [[0.30, -45], [0.30, 0], [0.30, 45]]  # distance (m), bearing (degrees)
