# The MuJoCo issue's wall-time criterion over seeds: a Table-1 run on each backend. One seed said
# 0.60 x (docs/results.md section 5): 0.45 x per fitness case, but that evolution took another path
# (a more varied population, so fewer cases already known, and larger trees). Run it alone with
# --workers 2 so that every run's wall_s (summary.csv) is measured alike.
name: backends_table1
base: ../lamp_hop_table1.yaml
vary: sim.backend
values: [pybullet, mujoco]
seeds: [1, 2, 3]
