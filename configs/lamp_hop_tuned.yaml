# GP-97 §4 summary: as fit as Table 1 at half the cost.
name: lamp_hop_tuned
seed: 1
character: lamp
task:
  name: hop
  duration: 3.0
  hit_tolerance: 0.015
sim:
  dt: 1/240
cases:
  count: 6
  goal_range: [0.05, 0.60]
gp:
  population: 250
  generations: 30
  selection: tournament
  tournament_size: 6
  crossover_rate: 0.8
fitness:
  phase: sqrt
