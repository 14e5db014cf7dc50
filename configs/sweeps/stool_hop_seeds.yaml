# The stool's hop recipe (configs/stool_hop_aimed.yaml: with the step at the X), seeds 1-5, each judged on 20
# held-out goals of 5-25 cm.
name: stool_hop_seeds
base: ../stool_hop_aimed.yaml
set: {}
vary: fitness.miss_weight
values: [1.0]
seeds: [1, 2, 3, 4, 5]
heldout: "0.05:0.25:20"
