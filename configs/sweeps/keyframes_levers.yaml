# The key-poses task, two levers against its two misses (section 4: the crouch 11.5 degrees off,
# the target 10; the final error 3.17 cm, the target 3; 3 falls in 20 on seed 1, 16 on seed 2):
#   crouch2: the crouch weighs 2 (the animator's "this pose matters most"), the other keys 1;
#   crouch2_fall3: the same with a fall weighing 3, as section 1 measured for the hop;
#   crouch2_fall3_from_hop: the same, started from the lamp's robust straight hop (gp.start_from).
name: keyframes_levers
base: ../lamp_keyframes.yaml
set: {}
vary: task.params.keys
values:
  - label: crouch2
    set:
      task.params.keys:
        - {t: 0.4, joints: {j0: 20, j1: -25, j2: 25}, weight: 2.0}
        - {t: 0.7, min_height: 0.03, weight: 1.0}
        - {t: 1.5, position: goal, weight: 1.0}
  - label: crouch2_fall3
    set:
      fitness.weights.fall: 3.0
      task.params.keys:
        - {t: 0.4, joints: {j0: 20, j1: -25, j2: 25}, weight: 2.0}
        - {t: 0.7, min_height: 0.03, weight: 1.0}
        - {t: 1.5, position: goal, weight: 1.0}
  - label: crouch2_fall3_from_hop
    set:
      fitness.weights.fall: 3.0
      gp.start_from: [../docs/results/fall3_seed1.sexp]
      task.params.keys:
        - {t: 0.4, joints: {j0: 20, j1: -25, j2: 25}, weight: 2.0}
        - {t: 0.7, min_height: 0.03, weight: 1.0}
        - {t: 1.5, position: goal, weight: 1.0}
seeds: [1]
