# The hop recipe from the aimed hop (configs/lamp_hop_aimed.yaml) over seeds 1-15: robust and hopping on
# 20 held-out goals (robust: mean <= 3 cm, >= 10 within 1.5 cm, <= 2 falls; hops: docs/reference.md).
# Its runs are those of configs/sweeps/hop_recipe_aimed.yaml's "aimed" arm, bit for bit (the same base
# and the same start), so seeds 1-5 can be copied from there; they come last, the confirmation seeds 6-15
# first.
name: hop_aimed
base: ../lamp_hop_flight.yaml
vary: gp.start_from
values:
  - {label: aimed, set: {gp.start_from: [../docs/results/clock_hop_lamp_aimed.sexp]}}
seeds: [6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 1, 2, 3, 4, 5]
heldout: "0.05:0.60:20"
