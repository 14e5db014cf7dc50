# The key-poses task on more seeds: configs/lamp_keyframes.yaml as it is, seeds 1-3.
name: keyframes_seeds
base: ../lamp_keyframes.yaml
set: {}
vary: fitness.weights.keys
values: [3.0]
seeds: [1, 2, 3]
