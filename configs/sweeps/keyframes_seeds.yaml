# The key-poses task on more seeds: configs/lamp_keyframes.yaml as it is, seeds 2-3 (seed 1 is its own run).
name: keyframes_seeds
base: ../lamp_keyframes.yaml
set: {}
vary: fitness.weights.keys
values: [3.0]
seeds: [2, 3]
