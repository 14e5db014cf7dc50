# The recipe for real work (docs/results.md section 1, "Reliable skills", and section 5): GP-97's
# tuned parameters (M = 250, tournament 6, Pc = 0.8) with the levers that moved the seeds' held-out
# distances, evolved on MuJoCo:
#   - down-sampling: a stratified pool of 16 goals, 4 of them (one per quarter of the pool)
#     judged each generation, so every goal distance is trained;
#   - the best of run chosen on 8 validation goals it never trained on;
#   - a 1 s rest window after the allotment, the final distance read at its end;
#   - falls weighing 3 (30 cm of distance), so a lunge that lands on the X loses to a hop that stands;
#   - an allotment that grows with the goal's distance (task.params.pace: 0.1 m/s, 6 s at 60 cm), so a far
#     goal asks for no faster a gait than a near one;
#   - after the last generation, the constants of the 2 best controllers tuned by sep-CMA-ES;
#   - the MuJoCo backend: the same settings gave 4 robust controllers of seeds 1-5 on MuJoCo against
#     2 of 5 on pybullet (sim.backend: pybullet runs them there).
# Budget: at most 50,000 simulated cases (6,700 of them tuning), 240,000 simulated seconds at the
# cases' mean of 4.82 s. The MuJoCo runs of seeds 1-9 spent a median 225,817 s (1.06 x a median
# Table-1 run's) at 0.40 x pybullet's cost a case (tools/bench.py): about 0.42 of a Table-1 run on pybullet.
name: lamp_hop
seed: 1
character: lamp
task:
  name: hop
  duration: 3.0
  hit_tolerance: 0.015
  rest_time: 1.0           # s after the allotment: the final distance is read at rest
  params:
    pace: 0.1                # m/s: a goal beyond 0.3 m gets goal / 0.1 s of allotment
sim:
  backend: mujoco         # pip install luxogp brings it; pybullet stays the default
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
  max_simulations: 50000   # a cap, tuning and validation included
  selection: tournament
  tournament_size: 6
  crossover_rate: 0.8
  tune_top: 2              # tune the constants of the best 2 after the last generation
  tune_simulations: 6700
fitness:
  phase: sqrt
  weights:
    fall: 3.0              # a fall costs what 30 cm of distance does
export:
  clips: [0.10, 0.30, 0.50]
