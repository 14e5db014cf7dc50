# A quick run of the hop task (GP-97's fitness terms, unchanged) on Solo, the open-source quadruped
# (characters/solo): its 8 trees, one per hip and knee, evolved to carry it to goals 10-50 cm ahead.
name: solo_hop_quick
seed: 1
character: solo
task:
  name: hop
  duration: 3.0
  hit_tolerance: 0.015
sim:
  backend: mujoco    # its meshes collide as convex hulls; MuJoCo steps them faster than pybullet
  dt: 1/240
cases:
  count: 3
  goal_range: [0.10, 0.50]
gp:
  population: 150
  generations: 12
  selection: tournament
  tournament_size: 6
  crossover_rate: 0.9
fitness:
  phase: sqrt
