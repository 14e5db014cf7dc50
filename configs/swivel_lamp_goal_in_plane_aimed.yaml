# The goal in the plane in hops, from a clock that turns, then hops (issue: hops an animator would keep,
# item 5).  Started from the lamp's straight hop (configs/swivel_lamp_goal_in_plane_flight.yaml) the swivel
# lamp hops at every bearing along its start heading; here the start is a clock made for it:
#   python tools/clock_hop.py --aim --character swivel_lamp --template docs/results/plane_flight_seed1.sexp \
#       --fixed swivel=goal_bearing --bearings -45 0 45 --out docs/results/clock_hop_swivel_aimed.sexp
# the yaw joint held on the goal's bearing, the three pitch joints on one clock, the hops shrinking as the
# X nears (7.8 cm mean error on the held-out grid, hops on 16 of 16 goals, 2 falls).  Evolution's job: aim.
name: swivel_lamp_goal_in_plane_aimed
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
  start_from: [../docs/results/clock_hop_swivel_aimed.sexp]
  start_share: 0.1
fitness:
  phase: sqrt
  weights: {fall: 3.0}
export:
  clips: [[0.30, -45], [0.30, 0], [0.30, 45]]  # distance (m), bearing (degrees)
