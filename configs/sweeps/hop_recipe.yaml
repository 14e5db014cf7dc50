# The hop recipe, configs/lamp_hop_flight.yaml, over seeds 1-15 (issue: hops an animator would keep):
# hop_flight's terms, sin, and a tenth of the first generation started from the clock hop.
# Judged on 20 held-out goals: robust (mean <= 3 cm, >= 10 within 1.5 cm, <= 2 falls) and hops.
# The same start on plain hop (no term asks for flight) is configs/sweeps/hop_recipe_terms.yaml; the
# recipe without the start on hop_flight is configs/sweeps/flight_recipe.yaml; the recipe itself is
# published (docs/results/recipe_seed*.sexp; none hops).
name: hop_recipe
base: ../lamp_hop_flight.yaml
vary: task.name
values:
  - {label: start_flight, set: {task.name: hop_flight}}
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]
heldout: "0.05:0.60:20"
