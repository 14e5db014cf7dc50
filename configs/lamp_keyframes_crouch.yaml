# Key poses in hops, from a start that holds the keyed crouch (issue: hops an animator would keep, item 5):
# configs/lamp_keyframes_heavy.yaml started from the aimed hop recipe's seed 3 and bent its first swing
# only part of the way to the 0.4 s key (14.5 degrees off, the target 10).  Here the start is that hop
# with every keyed joint holding the key's angle until the key's time, then the hop:
#   python tools/key_start.py --config configs/lamp_keyframes_crouch.yaml \
#       --start docs/results/hop_aimed_seed3.sexp --out docs/results/key_start_crouch.sexp
# Everything else as lamp_keyframes_heavy.yaml.
name: lamp_keyframes_crouch
seed: 1
character: lamp
task:
  name: keyframes
  duration: 2.0
  hit_tolerance: 0.015
  rest_time: 1.0
  terms: [chatter, shuffle]   # hop_flight's flight terms, added to the keys
  params:
    pace: 0.1               # the hop recipe's: a goal beyond 0.2 m gets goal / 0.1 s
    keys:
      - {t: 0.4, joints: {j0: 20, j1: -25, j2: 25}, weight: 2.0}    # crouch: lean in, arms folded, head low
      - {t: 0.7, min_height: 0.03, weight: 1.0}                        # in the air: base 1.75 cm off the floor
sim:
  backend: mujoco
  dt: 1/240
cases:
  count: 6
  goal_range: [0.10, 0.40]
  validation: 6
  validate_top: 3
gp:
  population: 250
  generations: 30
  max_simulations: 30000
  selection: tournament
  tournament_size: 6
  crossover_rate: 0.8
  tune_top: 2
  tune_simulations: 3000
  functions: ["+", "-", "*", "%", "ifltz", "sin"]
  start_from: [../docs/results/key_start_crouch.sexp]
fitness:
  phase: sqrt
  # every key missed entirely (30 degrees, 10 cm) weighs as 60 cm of final distance, a fall as 30 cm
  weights: {keys: 6.0, fall: 3.0}
export:
  clips: [0.10, 0.25, 0.40]
