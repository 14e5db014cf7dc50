# The goal in the plane in hops, the lamp steering by where its base faces (issue: hops an animator would
# keep, item 5).  From the swivel clock (configs/swivel_lamp_goal_in_plane_aimed.yaml) the misses were at
# the wide bearings: the base counter-rotates under the hopping lamp (-37 degrees by the end of a +60 degree
# goal), so an arm held on the goal's bearing relative to the base points 20-40 degrees short.  Here the
# task has the heading sensor, and the start is the same clock with its yaw on the bearing relative to the
# base's heading, the aim chosen anew:
#   python tools/clock_hop.py --aim --clock docs/results/clock_hop_swivel_aimed.sexp --character swivel_lamp \
#       --template configs/swivel_lamp_goal_in_plane_heading.yaml --fixed "swivel=(- goal_bearing heading)" \
#       --bearings -45 0 45 --out docs/results/clock_hop_swivel_heading.sexp
name: swivel_lamp_goal_in_plane_heading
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
    heading_sensor: true    # the sensor "heading": where the base faces (it turns under the lamp as it hops)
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
  start_from: [../docs/results/clock_hop_swivel_heading.sexp]
  start_share: 0.1
fitness:
  phase: sqrt
  weights: {fall: 3.0}
export:
  clips: [[0.30, -45], [0.30, 0], [0.30, 45]]  # distance (m), bearing (degrees)
