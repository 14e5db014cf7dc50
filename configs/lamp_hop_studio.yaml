# The animator in the loop (luxogp run configs/lamp_hop_studio.yaml --interactive): the README demo's run
# (configs/lamp_hop_quick.yaml: a hand-made hop aimed in 12 generations) with a round of picks in the browser
# after generations 3, 6 and 9. The motion figures (task.terms: apex, landings, airtime) weigh nothing in
# the fitness: they are what a candidate's motion is described by, for the gallery's variety and for the
# preference term. Without --interactive (or --picks) it runs as lamp_hop_quick does, bit for bit.
name: lamp_hop_studio
seed: 1
character: lamp
task:
  name: hop_flight
  duration: 3.0
  hit_tolerance: 0.015
  rest_time: 1.0
  params:
    pace: 0.1
  terms: [apex, landings, airtime]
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
interactive:
  every: 3                 # a round after generations 3, 6 and 9 (never after the last)
  gallery: 6               # candidates a round, good and unlike each other
  pool: 30                 # ... chosen among the 30 best distinct
  timeout: 600             # s the run waits for picks, then goes on without
  goals: [0.15, 0.30]      # each candidate shown on these
  favourites_as: [parents, preference]
  preference_weight: 0.3   # fitness units per unit of distance to the nearest favourite's figures
  parent_share: 0.2        # of the next generation: copies and children of the favourites
