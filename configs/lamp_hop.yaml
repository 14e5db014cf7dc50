# The config for real work: a hopping skill that holds on goals it was not trained on.
# Everything GP-97's Table 1 leaves fixed is made to generalise: a pool of 16 stratified goals
# of which each generation sees a fresh one-per-quarter subset of 4, a case judged standing
# (a fall or a base still moving after a 1 s rest window scores no better than not moving),
# semi-dynamic epsilon-lexicase over the per-goal errors, and the best of run chosen on 8
# validation goals. A budget of simulations, not a number of generations, ends the run.
name: lamp_hop
seed: 1
character: lamp
task:
  name: hop
  duration: 3.0
  hit_tolerance: 0.015
  rest_time: 1.0         # s after the allotment: the final distance is read at rest
sim:
  dt: 1/240
cases:
  count: 16              # the training pool
  goal_range: [0.05, 0.60]
  sampling: stratified
  subset: 4              # goals per generation, one from each quarter of the pool
  resample_every: 1
  validation: 8          # the best of run is chosen on these, never on the training goals
  validate_top: 3
gp:
  population: 300
  generations: 100       # at most; the budget below ends the run first
  max_simulations: 25000
  selection: lexicase
  tournament_size: 6
  crossover_rate: 0.9
fitness:
  phase: constant
  must_stand: true
  rest_speed: 0.05       # m/s: faster than this at the end is still moving
export:
  clips: [0.10, 0.30, 0.50]  # three goals, not the 16 of the pool
