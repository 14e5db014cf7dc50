# GP-97 Table 1: a robust forward-locomotion controller for the lamp.
name: lamp_hop_table1
seed: 1
character: lamp
task:
  name: hop
  duration: 3.0          # s; the paper does not give the allotment
  hit_tolerance: 0.015   # m (Table 1: hits within 1.5 cm)
sim:
  dt: 1/240
cases:
  count: 6               # Nfc
  goal_range: [0.05, 0.60]
gp:
  population: 400        # M
  generations: 50        # G
  selection: tournament
  tournament_size: 6
  crossover_rate: 0.9    # Pc; the rest is reproduction
fitness:
  phase: sqrt            # phi = sqrt(g / (G - 1))
