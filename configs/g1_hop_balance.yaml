# The G1 with what a biped needs to stay up: the attitude terminals (task.params.attitude: the base's pitch and
# roll, for balance), its flights judged by the floor (task.params.air), and the stool's step at the X
# (fitness.miss_weight), on goals of 10-30 cm; from random trees, a budget of at most 6,000 simulated cases (a
# G1 case costs about 30 times a lamp's). It is also the template of the G1's gait search
# (tools/gait_search.py --family biped --template configs/g1_hop_balance.yaml); as an evolution it has not been
# run yet. Held out: 0.10:0.30:20.
name: g1_hop_balance
seed: 1
character: g1
task:
  name: hop_flight       # hop's terms plus chatter and shuffle: a buzz or a slide costs fitness
  duration: 3.0
  hit_tolerance: 0.015
  rest_time: 1.0           # s after the allotment: the final distance is read at rest
  params:
    pace: 0.1                # m/s: a goal beyond 0.3 m gets goal / 0.1 s of allotment
    attitude: true           # terminals pitch and roll: the base's tilt, degrees
    air: floor               # in the air: no link on the floor
sim:
  backend: mujoco
  dt: 1/480   # its springs' step (max_dt in characters/g1/character.yaml)
cases:
  count: 16                # the pool of training goals
  goal_range: [0.10, 0.30]
  sampling: stratified
  subset: 4                # judged on 4 of them each generation
  validation: 8            # the best of run is chosen on these
  validate_top: 3
gp:
  population: 150
  generations: 10
  max_simulations: 6000    # a cap, tuning and validation included
  selection: tournament
  tournament_size: 6
  crossover_rate: 0.8
  functions: ["+", "-", "*", "%", "ifltz", "sin"]
  tune_top: 2              # tune the constants of the best 2 after the last generation
  tune_simulations: 800
fitness:
  phase: sqrt
  weights:
    fall: 3.0              # a fall costs what 30 cm of distance does
  miss_weight: 1.0         # the step at the X: ending within 1.5 cm is worth 10 cm of distance
export:
  clips: [0.10, 0.20, 0.30]
