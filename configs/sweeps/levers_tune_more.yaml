# Reliable skills, screening: a larger share of the budget for constant tuning. The same arm
# as levers_tune.yaml (tuned parameters, 1 s rest window, 25,000 simulated cases) with
# 8,000 of the cases spent on sep-CMA-ES over the constants of the 2 best controllers
# instead of 3,000 over 3: does deeper tuning turn the near misses into robust controllers?
name: levers_tune_more
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 25000, gp.tune_top: 2}
vary: gp.tune_simulations
values: [8000]
seeds: [1, 2, 3, 4, 5]
