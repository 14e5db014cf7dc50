# The former README demo: the quick budget from random trees on pybullet, GP-97's hop task. It does not
# hop: it rocks on the rim of its base and ends in a leap short of the goal (docs/results.md, "Hops").
# The sweeps that screened levers at this budget (configs/sweeps/flight_pilot.yaml, smoke.yaml) use it.
name: lamp_hop_quick_scratch
seed: 1
character: lamp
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
