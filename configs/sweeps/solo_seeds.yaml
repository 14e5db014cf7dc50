# Solo on the recipe (configs/solo_hop.yaml), seeds 1-5, each judged on 20 held-out goals of 10-50 cm.
name: solo_seeds
base: ../solo_hop.yaml
set: {}
vary: fitness.weights.fall
values: [3.0]
seeds: [1, 2, 3, 4, 5]
heldout: "0.10:0.50:20"
