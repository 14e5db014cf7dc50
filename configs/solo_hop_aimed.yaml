# Solo's hop recipe: the lamp's (configs/lamp_hop_aimed.yaml) on Solo's goals (10-50 cm), started from
# docs/results/gait_solo.sexp -- its own aimed bound (tools/gait_search.py: the front legs on one clock, the
# hind legs on another), a tenth of the first generation -- with the stool's step at the X
# (fitness.miss_weight: a goal that does not end within 1.5 cm pays 1 more, the cost of 10 cm), its flights
# judged by the floor (task.params.air: floor: by the base test, standing a millimetre taller than at the start
# is flight), shuffle weighing four times its default and still a fifth of it. The swivel lamp's budget (at
# most 15,000 simulated cases). Held out: 0.10:0.50:20.
name: solo_hop_aimed
seed: 1
character: solo
task:
  name: hop_flight       # hop's terms plus chatter and shuffle: a buzz or a slide costs fitness
  duration: 3.0
  hit_tolerance: 0.015
  rest_time: 1.0           # s after the allotment: the final distance is read at rest
  params:
    pace: 0.1                # m/s: a goal beyond 0.3 m gets goal / 0.1 s of allotment
    air: floor               # in the air: no link on the floor (the base test counts standing tall as flight)
sim:
  backend: mujoco
  dt: 1/240
cases:
  count: 16                # the pool of training goals
  goal_range: [0.10, 0.50]
  sampling: stratified
  subset: 4                # judged on 4 of them each generation
  validation: 8            # the best of run is chosen on these
  validate_top: 3
gp:
  population: 150
  generations: 20
  max_simulations: 15000   # a cap, tuning and validation included
  selection: tournament
  tournament_size: 6
  crossover_rate: 0.8
  functions: ["+", "-", "*", "%", "ifltz", "sin"]
  start_from: [../docs/results/gait_solo.sexp]   # a tenth of generation 0 (gp.start_share)
  tune_top: 2              # tune the constants of the best 2 after the last generation
  tune_simulations: 2000
fitness:
  phase: sqrt
  weights:
    fall: 3.0              # a fall costs what 30 cm of distance does
    shuffle: 2.0           # four times the default: at 0.5, seeds 1 and 2 traded the bound for a shuffle
    still: 0.1             # a fifth of the default: at 0.5, seeds 2-4 traded the aim for less motion about the X
  miss_weight: 1.0         # the step at the X: ending within 1.5 cm is worth 10 cm of distance
export:
  clips: [0.10, 0.30, 0.50]
