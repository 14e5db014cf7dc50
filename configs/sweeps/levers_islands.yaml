# Reliable skills, screening: islands on top of the best arm so far (levers_tune.yaml: the tuned
# parameters, a 1 s rest window, constant tuning of the 3 best with 3,000 of the 25,000 cases).
# The 250 individuals breed as 5 islands of 50; every 5 generations each island's 2 best replace
# the next island's 2 worst (a ring). Five starts in one run, against "the seed decides".
name: levers_islands
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 25000, gp.tune_top: 3, gp.tune_simulations: 3000,
      gp.migration_interval: 5, gp.migrants: 2}
vary: gp.islands
values: [5]
seeds: [1, 2, 3, 4, 5]
