# The stool's hop recipe: the lamp's (configs/lamp_hop_aimed.yaml) on the stool's goals (5-25 cm), started
# from docs/results/gait_stool.sexp, its own aimed hop (tools/gait_search.py): a bound, the front hips on one
# clock, the back hips on another, in antiphase. A tenth of the first generation. The swivel lamp's budget (at
# most 15,000 simulated cases): the start already hops to the X; evolution keeps that and aims it. With a step
# in the main goal at the X (fitness.miss_weight), so that evolution cannot trade the stop for style. Held out:
# 0.05:0.25:20.
name: stool_hop_aimed
seed: 1
character: stool
task:
  name: hop_flight       # hop's terms plus chatter and shuffle: a buzz or a slide costs fitness
  duration: 3.0
  hit_tolerance: 0.015
  rest_time: 1.0           # s after the allotment: the final distance is read at rest
  params:
    pace: 0.1                # m/s: a goal beyond 0.3 m gets goal / 0.1 s of allotment
sim:
  backend: mujoco
  dt: 1/480   # its springs' step (max_dt in characters/stool/character.yaml)
cases:
  count: 16                # the pool of training goals
  goal_range: [0.05, 0.25]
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
  start_from: [../docs/results/gait_stool.sexp]   # a tenth of generation 0 (gp.start_share)
  tune_top: 2              # tune the constants of the best 2 after the last generation
  tune_simulations: 2000
fitness:
  phase: sqrt
  weights:
    fall: 3.0              # a fall costs what 30 cm of distance does
  miss_weight: 1.0         # the step at the X: ending within 1.5 cm is worth 10 cm of distance (without it, 2 of
                           # seeds 1-5 are robust: configs/sweeps/stool_hop_nostep_seeds.yaml)
export:
  clips: [0.05, 0.15, 0.25]
