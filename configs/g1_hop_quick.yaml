# A quick run of the hop task (GP-97's fitness terms, unchanged) on the Unitree G1 humanoid (characters/g1):
# its 29 trees, one per actuated joint, evolved to carry it to goals 10-50 cm ahead. Its light feet on stiff
# legs need a step of 1/480 s (the sidecar's max_dt).
name: g1_hop_quick
seed: 1
character: g1
task:
  name: hop
  duration: 3.0
  hit_tolerance: 0.015
sim:
  backend: mujoco    # its meshes collide as convex hulls; MuJoCo steps them 4.6x faster than pybullet
  dt: 1/480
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
