# The hop recipe started from an aimed hop (tools/clock_hop.py --aim): the same clock, its hops shrinking
# as the X nears, against the recipe's start (the clock gated at 5 cm), seeds 1-5. A full-size hop
# carries the lamp about 12 cm, so where the last one lands is a lottery, and evolution barely changes the
# clock (seeds 3 and 4 of the recipe end within 1.5 cm of 9 of 20 held-out goals, one short of robust).
# start_flight is configs/sweeps/hop_recipe.yaml's arm, the same runs bit for bit.
name: hop_recipe_aimed
base: ../lamp_hop_flight.yaml
vary: gp.start_from
values:
  - {label: start_flight, set: {gp.start_from: [../docs/results/clock_hop_lamp.sexp]}}
  - {label: aimed, set: {gp.start_from: [../docs/results/clock_hop_lamp_aimed.sexp]}}
seeds: [3, 4, 1, 2, 5]   # the two that miss by one goal first
heldout: "0.05:0.60:20"
