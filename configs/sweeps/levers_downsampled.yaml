# Reliable skills, screening: down-sampling at the full budget, and its control arm. A stratified
# pool of 16 goals seen 4 at a time (a fresh subset every generation, one goal per quarter of the
# pool), the best of run chosen on 8 validation goals, on the tuned parameters with a 1 s rest
# window, 25,000 simulated cases. With 4 cases an individual instead of 6, gp.generations is 60 so
# that the budget, not the generation cap, ends the run (at G = 30 the first down-sampled arm spent
# only 16,800). Tournament on the same down-sampled cases is the control arm the literature asks for
# (Geiger et al. 2025 found it about as good as epsilon-lexicase, and cheaper).
name: levers_downsampled
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 25000, gp.generations: 60, cases.count: 16,
      cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3}
vary: gp.selection
values:
  - {label: down-sampled tournament, set: {gp.selection: tournament}}
  - {label: down-sampled lexicase, set: {gp.selection: lexicase}}
seeds: [1, 2, 3, 4, 5]
