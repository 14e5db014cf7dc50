# GP-97's "L*xo Learns to Limbo" (Figure 4): the lamp hops to the X under a pole across its path,
# 18 cm from the start, for pole heights from 24 to 32 cm. One style term is added to hop's: a large
# penalty (pole, weight 5) when the head touches the pole. From scratch, at GP-97's fall weight of 1
# the lamp learns to lie down and crawl under every pole onto the X (a fall on every case), and at 3
# it learns nothing. So the run starts from the lamp's robust straight hop
# (docs/results/fall3_seed1.sexp, a tenth of the first generation) with a fall weighing 3: it learns
# to duck under the pole on its feet (docs/results.md section 4). Fitness cases are Poisson-disk
# samples over (goal distance, pole height); the best of run is chosen on validation cases it never
# trained on. Held out: luxogp evaluate RUN --goals 0.35:0.55:5@0.24:0.32:4
name: lamp_limbo
seed: 1
character: lamp
task:
  name: limbo
  duration: 2.5
  hit_tolerance: 0.015
  rest_time: 0.5
  params:
    pole_distance: 0.18
    height_range: [0.24, 0.32]
    contact_links: [head]
sim:
  dt: 1/240
cases:
  count: 12
  goal_range: [0.35, 0.55]
  subset: 4
  validation: 8
  validate_top: 3
gp:
  population: 250
  generations: 40
  max_simulations: 40000
  selection: tournament
  tournament_size: 6
  crossover_rate: 0.8
  tune_top: 2
  tune_simulations: 4000
  start_from: [../docs/results/fall3_seed1.sexp]
fitness:
  phase: sqrt
  weights: {fall: 3.0}
export:
  clips: [[0.40, 0.24], [0.45, 0.28], [0.50, 0.32]]  # goal distance (m), pole height (m)
