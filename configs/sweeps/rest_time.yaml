# Does judging a case after a rest window make controllers that stop on the X?
# (docs/results.md §1: evolved controllers time their arrival to the allotment.)
name: rest_time
base: ../lamp_hop_tuned.yaml
vary: task.rest_time
values: [0.0, 1.0]
seeds: [1, 2, 3, 4, 5]
