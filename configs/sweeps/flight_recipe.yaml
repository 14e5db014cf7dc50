# The levers for hops at the recipe's budget (issue: hops an animator would keep), seeds 1-5:
# the recipe on hop_flight (style terms that ask for flight and punish chatter), and hop_flight
# with an actuator that cannot buzz (the trees at 30 Hz, a 30 ms low-pass). The recipe itself is
# the baseline: its seeds 1-15 are published (docs/results/recipe_seed*.sexp; none hops).
# Judged on 20 held-out goals: robust (mean <= 3 cm, >= 10 within 1.5 cm, <= 2 falls) and hops.
name: flight_recipe
base: ../lamp_hop.yaml
vary: task.name
values:
  - {label: flight, set: {task.name: hop_flight}}
  - {label: flight_act, set: {task.name: hop_flight, sim.control_rate: 30, sim.target_smoothing: 0.03}}
seeds: [1, 2, 3, 4, 5]
heldout: "0.05:0.60:20"
