# The hopper's hop recipe (configs/hopper_hop_aimed.yaml), seeds 1-5, each judged on 20 held-out
# goals of 10-40 cm.
name: hopper_hop_seeds
base: ../hopper_hop_aimed.yaml
set: {}
vary: fitness.weights.fall
values: [3.0]
seeds: [1, 2, 3, 4, 5]
heldout: "0.10:0.40:20"
