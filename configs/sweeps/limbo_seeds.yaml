# The limbo on more seeds: configs/lamp_limbo.yaml as it is (started from the lamp's straight hop), seeds 2-3.
name: limbo_seeds
base: ../lamp_limbo.yaml
set: {}
vary: fitness.weights.pole
values: [5.0]
seeds: [2, 3]
