# The candidate config for real work: the best arm measured so far (docs/results.md §1,
# "Reliable skills"), the tuned parameters with a 1 s rest window and the constants of the
# 3 best controllers tuned by sep-CMA-ES after the last generation, in a budget of 25,000
# simulated cases (about 11 min on one core). It gave 1 robust controller in 10 seeds, so it
# is not yet the recipe the results page is after; the levers it does not use
# (gp.selection: lexicase, cases.subset, cases.validation, fitness.must_stand) were measured
# there and did not help at this budget.
name: lamp_hop
seed: 1
character: lamp
task:
  name: hop
  duration: 3.0
  hit_tolerance: 0.015
  rest_time: 1.0           # s after the allotment: the final distance is read at rest
sim:
  dt: 1/240
cases:
  count: 6
  goal_range: [0.05, 0.60]
gp:
  population: 250
  generations: 30          # at most; the budget may end the run first
  max_simulations: 25000   # tuning included
  selection: tournament
  tournament_size: 6
  crossover_rate: 0.8
  tune_top: 3              # tune the constants of the best 3 after the last generation
  tune_simulations: 3000
fitness:
  phase: sqrt
export:
  clips: [0.10, 0.30, 0.50]
