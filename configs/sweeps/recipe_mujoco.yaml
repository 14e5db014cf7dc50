# The MuJoCo issue's last criterion: the recipe of the reliable-skills issue (configs/lamp_hop.yaml,
# the paced arm: 2 of 5 robust on pybullet, docs/results.md section 1) evolved on MuJoCo over
# seeds 1-5, each run's best scored on the 20 held-out goals on the backend it was evolved on
# (the controller file records it). The same budget in simulated cases as on pybullet, so the
# runs' wall_s against recipe_pace's give the recipe's wall time on each backend. Seeds 6-15
# confirm it (the reliable-skills issue asks a recipe for 70 % of seeds 1-15).
name: recipe_mujoco
base: ../lamp_hop.yaml
vary: sim.backend
values: [mujoco]
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]
heldout: "0.05:0.60:20"  # each finished run scored on the 20 held-out goals at once
