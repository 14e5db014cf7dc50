# Reliable skills, screening one lever at a time on the strongest baseline measured so far:
# the tuned parameters with a 1 s rest window (docs/results.md §1, rest_time = 1 s, 5 seeds).
# Every arm has the same budget of 25,000 simulated fitness cases (the rest-window runs spent a
# median of 25,500) and is scored on the same 20 held-out goals.
#   lexicase:              semi-dynamic epsilon-lexicase on the run's 6 fixed goals (each goal's
#                          fitness, its fall and its motion after the goal: 18 cases)
#   down-sampled lexicase: the same on a stratified pool of 16 goals seen 4 at a time (a new
#                          subset every generation), the best of run chosen on 8 validation goals
name: levers_lexicase
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 25000}
vary: gp.selection
values:
  - {label: lexicase, set: {gp.selection: lexicase}}
  - label: down-sampled lexicase
    set: {gp.selection: lexicase, cases.count: 16, cases.sampling: stratified, cases.subset: 4,
          cases.validation: 8, cases.validate_top: 3}
seeds: [1, 2, 3, 4, 5]
