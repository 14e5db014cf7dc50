# The hop recipe (docs/results.md, "Hops"): configs/lamp_hop.yaml's recipe, asked to get there in hops
# and started from a hop:
#   - task hop_flight: hop's terms plus "chatter" (take-offs a second before arrival) and "shuffle" (the
#     share of the travel not made in flights of 0.1 s or more), so a buzz or a slide costs fitness;
#   - sin in the function set, and a tenth of the first generation copies of a hand-made hop,
#     docs/results/clock_hop_lamp.sexp: a square-wave clock per joint found by tools/clock_hop.py, gated
#     by the goal distance (the joints go neutral within 5 cm of the X). On its own it is robust and hops
#     on the 20 held-out goals; evolution's job is to aim it better and keep it hopping.
# Everything else, and the budget, as configs/lamp_hop.yaml (at most 50,000 simulated cases).
name: lamp_hop_flight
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
  start_from: [../docs/results/clock_hop_lamp.sexp]   # a tenth of generation 0 (gp.start_share)
  tune_top: 2              # tune the constants of the best 2 after the last generation
  tune_simulations: 6700
fitness:
  phase: sqrt
  weights:
    fall: 3.0              # a fall costs what 30 cm of distance does
export:
  clips: [0.10, 0.30, 0.50]
