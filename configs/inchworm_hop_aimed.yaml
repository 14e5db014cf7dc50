# The inchworm's hop recipe: the lamp's (configs/lamp_hop_aimed.yaml) on the inchworm's goals (4-16 cm),
# started from docs/results/gait_inchworm.sexp, its own aimed hop (tools/gait_search.py): the whole body hops,
# flights up to 6 cm. A tenth of the first generation. The swivel lamp's budget (at most 15,000 simulated
# cases): the start already hops to the X; evolution keeps that and aims it. Its flights are judged by the floor
# (task.params.air: floor): by the base test, an inchworm that arches its body a millimetre up is in the air, and
# evolution made it slide so (seed 1: no hop, 100 % of its travel in flights by that test). Held out: 0.04:0.16:20.
name: inchworm_hop_aimed
seed: 1
character: inchworm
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
  dt: 1/960   # its springs' step (max_dt in characters/inchworm/character.yaml)
cases:
  count: 16                # the pool of training goals
  goal_range: [0.04, 0.16]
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
  start_from: [../docs/results/gait_inchworm.sexp]   # a tenth of generation 0 (gp.start_share)
  tune_top: 2              # tune the constants of the best 2 after the last generation
  tune_simulations: 2000
fitness:
  phase: sqrt
  weights:
    fall: 3.0              # a fall costs what 30 cm of distance does
export:
  clips: [0.04, 0.10, 0.16]
