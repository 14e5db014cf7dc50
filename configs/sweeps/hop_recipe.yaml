# Screening the hop recipe (issue: hops an animator would keep), seeds 1-5 at the recipe's budget:
#   start_flight: configs/lamp_hop_flight.yaml (hop_flight's terms, sin, started from the clock hop);
#   start: the same start on plain hop (no term asks for flight): does evolution keep the hops?
# The recipe without a start on hop_flight is configs/sweeps/flight_recipe.yaml; the recipe itself is
# published (docs/results/recipe_seed*.sexp; none hops).
name: hop_recipe
base: ../lamp_hop_flight.yaml
vary: task.name
values:
  - {label: start_flight, set: {task.name: hop_flight}}
  - {label: start, set: {task.name: hop}}
seeds: [1, 2, 3, 4, 5]
heldout: "0.05:0.60:20"
