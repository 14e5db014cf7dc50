# Reliable skills, the recipe candidate at a Table-1 run's cost (60,000 cases of 4 s).
# Down-sampled tournament gave the smallest held-out distances of every arm at 25,000 cases
# (median 3.6 cm against about 9 cm), but the budget ended its runs at generation 30-38 of 60,
# while they still improved and with phi at 0.70-0.79, so falls never weighed fully; deeper
# constant tuning (8,000 cases over the 2 best) gave the best controller so far. Here both, with
# the budget a Table-1 run spends: a stratified pool of 16 goals seen 4 at a time, the best of run
# chosen on 8 validation goals, 60 generations, then sep-CMA-ES on the 2 best.
name: recipe_ds60k
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 60000, gp.generations: 60, cases.count: 16,
      cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3,
      gp.selection: tournament, gp.tune_top: 2}
vary: gp.tune_simulations
values: [8000]
seeds: [1, 2, 3, 4, 5]
