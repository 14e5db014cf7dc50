# The hop recipe (docs/results.md, "Hops"): configs/lamp_hop_flight.yaml started from the aimed hop,
# docs/results/clock_hop_lamp_aimed.sexp (tools/clock_hop.py --aim): the clock hop whose hops shrink as the
# X nears, so the last one lands on it. Everything else as lamp_hop_flight.yaml:
#   - task hop_flight: hop's terms plus "chatter" (take-offs a second before arrival) and "shuffle" (the
#     share of the travel not made in flights of 0.1 s or more), so a buzz or a slide costs fitness;
#   - sin in the function set, and a tenth of the first generation copies of the aimed hop;
#   - configs/lamp_hop.yaml's recipe and budget (at most 50,000 simulated cases), on MuJoCo.
name: lamp_hop_aimed
seed: 1
character: lamp
task:
  name: hop_flight       # hop's terms plus chatter and shuffle (see above)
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
  goal_range: [0.05, 0.60]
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
  start_from: [../docs/results/clock_hop_lamp_aimed.sexp]   # a tenth of generation 0 (gp.start_share)
  tune_top: 2              # tune the constants of the best 2 after the last generation
  tune_simulations: 6700
fitness:
  phase: sqrt
  weights:
    fall: 3.0              # a fall costs what 30 cm of distance does
export:
  clips: [0.10, 0.30, 0.50]
