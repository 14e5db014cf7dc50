# The next screening of the hop recipe (not yet run): seeds 3 and 4 of configs/sweeps/hop_recipe.yaml hop on
# every goal but end within 1.5 cm of 9 of 20 held-out goals, one short of the target, because the best of
# run is chosen by a fitness that barely tells 2 cm from 0. The step at the X (docs/results.md, thirteenth
# and fifteenth screenings) counts exactly that: in tuning and the final choice only (tune_miss), or in the
# whole run (miss). start_flight is hop_recipe's arm, the same runs bit for bit.
name: hop_recipe_miss
base: ../lamp_hop_flight.yaml
vary: fitness.miss_weight
values:
  - {label: start_flight, set: {fitness.miss_weight: 0.0}}
  - {label: tune_miss, set: {gp.tune_miss_weight: 1.0}}
  - {label: miss, set: {fitness.miss_weight: 1.0}}
seeds: [3, 4, 1, 2, 5]   # the two that miss by one goal first
heldout: "0.05:0.60:20"
