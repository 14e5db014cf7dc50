# Reliable skills, screening: epsilon-lexicase against its control arm, tournament selection on
# the same down-sampled cases (Geiger et al. 2025), everything else as configs/lamp_hop.yaml.
# Same simulation budget per run (gp.max_simulations), scored on 20 held-out goals.
name: levers_selection
base: ../lamp_hop.yaml
vary: gp.selection
values: [tournament, lexicase]
seeds: [1, 2, 3, 4, 5]
