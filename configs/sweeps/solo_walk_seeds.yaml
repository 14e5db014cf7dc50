# Solo walking (configs/solo_walk.yaml, the recipe started from Solo's clock gait), seeds 1-5, each judged
# on 20 held-out goals of 10-50 cm. Seed 1 is docs/results/solo_walk_seed1.sexp.
name: solo_walk_seeds
base: ../solo_walk.yaml
set: {}
vary: fitness.weights.fall
values: [3.0]
seeds: [2, 3, 4, 5, 1]
heldout: "0.10:0.50:20"
