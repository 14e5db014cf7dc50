# Solo walking: the recipe (configs/solo_hop.yaml) started from Solo's own clock gait,
# docs/results/clock_hop_solo_aimed.sexp (tools/clock_hop.py --aim --character solo --template
# configs/solo_hop.yaml --range 0.10 0.50 --box 0.5): a tenth of the first generation copies of it, sin in the
# function set. Held out: 0.10:0.50:20.
name: solo_walk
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
  functions: ["+", "-", "*", "%", "ifltz", "sin"]
  start_from: [../docs/results/clock_hop_solo_aimed.sexp]   # a tenth of generation 0 (gp.start_share)
  tune_top: 2              # tune the constants of the best 2 after the last generation
  tune_simulations: 6700
fitness:
  phase: sqrt
  weights:
    fall: 3.0              # a fall costs what 30 cm of distance does
export:
  clips: [0.10, 0.30, 0.50]
