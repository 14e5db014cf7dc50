# The goal in the plane on more seeds: configs/swivel_lamp_goal_in_plane.yaml as it is (started from the
# lamp's straight hop), seeds 2-3.
name: plane_seeds
base: ../swivel_lamp_goal_in_plane.yaml
set: {}
vary: fitness.weights.fall
values: [3.0]
seeds: [2, 3]
