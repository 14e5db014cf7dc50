# The recipe for accuracy (configs/lamp_hop.yaml: the same terms, budget and MuJoCo) on Solo, the
# open-source quadruped (characters/solo), over its goals of 10-50 cm: held out, 0.10:0.50:20.
name: solo_hop
seed: 1
character: solo
task:
  name: hop
  duration: 3.0
  hit_tolerance: 0.015
  rest_time: 1.0           # s after the allotment: the final distance is read at rest
  params:
    pace: 0.1                # m/s: a goal beyond 0.3 m gets goal / 0.1 s of allotment
sim:
  backend: mujoco         # pip install luxogp brings it; pybullet stays the default
  dt: 1/240
cases:
  count: 16                # the pool of training goals
  goal_range: [0.10, 0.50]
  sampling: stratified
  subset: 4                # judged on 4 of them each generation
  validation: 8            # the best of run is chosen on these
  validate_top: 3
gp:
  population: 250
  generations: 60
  max_simulations: 50000   # a cap, tuning and validation included
  selection: tournament
  tournament_size: 6
  crossover_rate: 0.8
  tune_top: 2              # tune the constants of the best 2 after the last generation
  tune_simulations: 6700
fitness:
  phase: sqrt
  weights:
    fall: 3.0              # a fall costs what 30 cm of distance does
export:
  clips: [0.10, 0.30, 0.50]
