# The stool's hop recipe without its step at the X (fitness.miss_weight 0), seeds 1-5, each judged on 20
# held-out goals of 5-25 cm: 2 robust. Evolution aims the bound worse than it starts on seeds 1-3.
name: stool_hop_nostep_seeds
base: ../stool_hop_aimed.yaml
set: {fitness.miss_weight: 0.0}
vary: fitness.weights.fall
values: [3.0]
seeds: [1, 2, 3, 4, 5]
heldout: "0.05:0.25:20"
