# Directed motion: the lamp hops to the X through three poses an animator keyed - crouch low at
# 0.4 s, be in the air at 0.7 s, land on the X by 1.5 s and stay there. The keys are a style term
# (keys, in [0, 1]) beside GP-97's; evolution fills in physically plausible motion around them.
# luxogp evaluate RUN prints the deviation at each key; the filmstrip shows the keys as ghosts.
# The run starts from the lamp's robust straight hop (docs/results/fall3_seed1.sexp, a tenth of the
# first generation), the crouch weighs twice the other keys and a fall weighs 3: from scratch the
# crouch came to 11.5 degrees with the hop 3.2 cm off (docs/results.md section 4).
name: lamp_keyframes
seed: 1
character: lamp
task:
  name: keyframes
  duration: 2.0
  hit_tolerance: 0.015
  rest_time: 0.5
  params:
    keys:
      - {t: 0.4, joints: {j0: 20, j1: -25, j2: 25}, weight: 2.0}    # crouch: lean in, arms folded, head low
      - {t: 0.7, min_height: 0.03, weight: 1.0}                        # in the air: base 1.75 cm off the floor
      - {t: 1.5, position: goal, weight: 1.0}                          # landed on the X
sim:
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
  start_from: [../docs/results/fall3_seed1.sexp]
fitness:
  phase: sqrt
  # every key missed entirely (30 degrees, 10 cm) weighs as 30 cm of final distance, a fall as 30 cm
  weights: {keys: 3.0, fall: 3.0}
export:
  clips: [0.10, 0.25, 0.40]
