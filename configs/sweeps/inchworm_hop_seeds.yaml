# The inchworm's hop recipe (configs/inchworm_hop_aimed.yaml), seeds 1-5, each judged on 20 held-out
# goals of 4-16 cm.
name: inchworm_hop_seeds
base: ../inchworm_hop_aimed.yaml
set: {}
vary: fitness.weights.fall
values: [3.0]
seeds: [1, 2, 3, 4, 5]
heldout: "0.04:0.16:20"
