# Reliable skills, screening: epsilon-lexicase against its control arm, tournament selection on
# the same down-sampled cases (Geiger et al. 2025), everything else as the first draft of
# configs/lamp_hop.yaml (its settings are spelled out here, since that file has moved on).
# Same simulation budget per run (gp.max_simulations), scored on 20 held-out goals.
name: levers_selection
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, cases.count: 16, cases.sampling: stratified, cases.subset: 4, cases.resample_every: 1,
      cases.validation: 8, cases.validate_top: 3, gp.population: 300, gp.generations: 100,
      gp.max_simulations: 25000, gp.crossover_rate: 0.9, fitness.phase: constant, fitness.must_stand: true,
      fitness.rest_speed: 0.05}
vary: gp.selection
values: [tournament, lexicase]
seeds: [1, 2, 3, 4, 5]
