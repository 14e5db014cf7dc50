# A quick run of the hop task (GP-97's fitness terms, unchanged) on the swivel_lamp: a few minutes on 2 cores.
name: swivel_lamp_hop_quick
seed: 1
character: swivel_lamp
task:
  name: hop
  duration: 2.0
  hit_tolerance: 0.015
sim:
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
fitness:
  phase: sqrt
