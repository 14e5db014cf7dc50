# The README demo: a short run that starts from a hop and aims it, in under 2 minutes on 2 cores.
# From random trees this budget does not hop (configs/lamp_hop_quick_scratch.yaml, the former demo, rocks
# and falls); so a tenth of the first generation are copies of a hand-made hop, the square-wave clock of
# docs/results/clock_hop_lamp.sexp (tools/clock_hop.py), and the task, hop_flight, makes a buzz or a slide
# cost fitness. The recipe's settings otherwise (MuJoCo, the pace, the rest window, falls weighing 3).
name: lamp_hop_quick
seed: 1
character: lamp
task:
  name: hop_flight
  duration: 3.0
  hit_tolerance: 0.015
  rest_time: 1.0
  params:
    pace: 0.1
sim:
  backend: mujoco
  dt: 1/240
cases:
  count: 3
  goal_range: [0.10, 0.40]
gp:
  population: 150
  generations: 12
  selection: tournament
  tournament_size: 6
  crossover_rate: 0.9
  functions: ["+", "-", "*", "%", "ifltz", "sin"]
  start_from: [../docs/results/clock_hop_lamp.sexp]
fitness:
  phase: sqrt
  weights:
    fall: 3.0
