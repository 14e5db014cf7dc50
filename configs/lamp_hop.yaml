# The candidate config for real work: the best arm measured so far (docs/results.md section 1,
# "Reliable skills", third screening). GP-97's tuned parameters (M = 250, tournament 6, Pc = 0.8)
# with the levers that moved every seed's held-out distance:
#   - down-sampling: a stratified pool of 16 goals, 4 of them (one per quarter of the pool)
#     judged each generation, so every goal distance is trained;
#   - the best of run chosen on 8 validation goals it never trained on;
#   - a 1 s rest window after the 3 s allotment, the final distance read at its end;
#   - after generation 60, the constants of the 2 best controllers tuned by sep-CMA-ES.
# Budget: at most 60,000 simulated cases of 4 s, tuning and validation included; the runs end at
# generation 60 after a median of 46,542 (0.87 of a median Table-1 run in simulated time).
# Over seeds 1-5 it gave the smallest held-out errors of any arm (median 3.1 cm) and 1 robust
# controller of 5 (seed 4): not yet the reliable recipe. Its failure mode is a crawl onto the X;
# fitness.weights.fall: 3 removes it but leaves 4 seeds of 5 short of the X (also 1 of 5).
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
  count: 16                # the pool of training goals
  goal_range: [0.05, 0.60]
  sampling: stratified
  subset: 4                # judged on 4 of them each generation
  validation: 8            # the best of run is chosen on these
  validate_top: 3
gp:
  population: 250
  generations: 60
  max_simulations: 60000   # a cap, tuning and validation included
  selection: tournament
  tournament_size: 6
  crossover_rate: 0.8
  tune_top: 2              # tune the constants of the best 2 after the last generation
  tune_simulations: 8000
fitness:
  phase: sqrt
export:
  clips: [0.10, 0.30, 0.50]
