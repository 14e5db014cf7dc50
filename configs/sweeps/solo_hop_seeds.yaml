# Solo's hop recipe (configs/solo_hop_aimed.yaml), seeds 1-5, each judged on 20 held-out goals of 10-50 cm.
name: solo_hop_seeds
base: ../solo_hop_aimed.yaml
set: {}
vary: fitness.miss_weight
values: [1.0]
seeds: [1, 2, 3, 4, 5]
heldout: "0.10:0.50:20"
