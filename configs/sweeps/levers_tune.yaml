# Reliable skills, screening: constant tuning (sep-CMA-ES on the constants of the 3 best
# controllers after the last generation, 3,000 of the 25,000 simulated cases) on the
# strongest baseline measured so far, the tuned parameters with a 1 s rest window
# (docs/results.md §1, rest_time = 1 s, 5 seeds), scored on the same 20 held-out goals.
name: levers_tune
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 25000, gp.tune_simulations: 3000}
vary: gp.tune_top
values: [3]
seeds: [1, 2, 3, 4, 5]
