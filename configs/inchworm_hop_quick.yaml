# A quick run of the hop task (GP-97's fitness terms, unchanged) on the inchworm: a few minutes on 2 cores.
name: inchworm_hop_quick
seed: 1
character: inchworm
task:
  name: hop
  duration: 3.0
  hit_tolerance: 0.015
sim:
  dt: 1/960   # its springs' step (max_dt in characters/inchworm/character.yaml)
cases:
  count: 3
  goal_range: [0.04, 0.16]
gp:
  population: 150
  generations: 12
  selection: tournament
  tournament_size: 6
  crossover_rate: 0.9
fitness:
  phase: sqrt
