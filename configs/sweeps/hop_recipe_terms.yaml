# Does the hop recipe need hop_flight's terms? configs/lamp_hop_flight.yaml (started from the clock hop)
# on hop_flight against plain hop (GP-97's terms only, nothing asks for flight), seeds 1-5.
# start_flight is configs/sweeps/hop_recipe.yaml's arm, the same runs bit for bit.
name: hop_recipe_terms
base: ../lamp_hop_flight.yaml
vary: task.name
values:
  - {label: start_flight, set: {task.name: hop_flight}}
  - {label: start, set: {task.name: hop}}
seeds: [1, 2, 3, 4, 5]
heldout: "0.05:0.60:20"
