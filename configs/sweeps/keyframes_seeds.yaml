# The key-poses task on more seeds: configs/lamp_keyframes.yaml as it is, seeds 2-3 (seed 1 is its own run).
# (docs/results.md section 4: both meet the target; its seeds 2-3 "from scratch" were made with the config
# before it started from the hop.)
name: keyframes_seeds
base: ../lamp_keyframes.yaml
set: {}
vary: fitness.weights.keys
values: [3.0]
seeds: [2, 3]
