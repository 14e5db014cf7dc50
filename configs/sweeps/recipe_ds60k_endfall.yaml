# Reliable skills: recipe_ds60k with a fall ending the case (task.params.end_on_fall). The down-sampled
# arm's best controllers reach the X by lying down and crawling (seed 1: falls on all 20 held-out
# goals at 2.5 cm); with early termination a crawl is scored where it tipped over, at the start,
# while a hop that falls as it lands keeps its distance, so "closer is better" still holds for
# the hops. Everything else as recipe_ds60k.
name: recipe_ds60k_endfall
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 60000, gp.generations: 60, cases.count: 16,
      cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3,
      gp.selection: tournament, gp.tune_top: 2, gp.tune_simulations: 8000}
vary: task.params.end_on_fall
values: [true]
seeds: [1, 2, 3, 4, 5]
