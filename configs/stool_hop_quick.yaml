# A quick run of the hop task (GP-97's fitness terms, unchanged) on the stool: a few minutes on 2 cores.
# The stool drags itself with rigid legs, so it gets a longer allotment and more generations than the others.
name: stool_hop_quick
seed: 1
character: stool
task:
  name: hop
  duration: 3.0
  hit_tolerance: 0.015
sim:
  dt: 1/480   # its springs' step (max_dt in characters/stool/character.yaml)
cases:
  count: 3
  goal_range: [0.05, 0.25]
gp:
  population: 200
  generations: 16
  selection: tournament
  tournament_size: 6
  crossover_rate: 0.9
fitness:
  phase: sqrt
