# Reliable skills: a fitness that asks for pace. The runs that miss converge on a feedback law on
# px that stops on the X but moves at about 0.1 m/s, so it runs out of the allotment beyond about
# 34 cm. GP-97's bonus for arriving early (the lateness term: time to first reach the goal over
# the allotment) weighs 0.25, so arriving at 1.5 s instead of 2.8 s is worth what 1 cm of
# distance is. Here it weighs 1.0 (4 cm for the same gain), a reward for a faster gait on every
# goal the controller reaches, not only on the far ones it misses. Everything else as
# recipe_ds60k_fall (down-sampled tournament, fall weight 3, 8,000 cases of tuning), within the
# same 60,000 cases of 4 s. Seed 1 is robust without the lever, so the seeds that fail run first.
name: recipe_early
base: ../lamp_hop_tuned.yaml
set: {task.rest_time: 1.0, gp.max_simulations: 60000, gp.generations: 60, cases.count: 16,
      cases.sampling: stratified, cases.subset: 4, cases.validation: 8, cases.validate_top: 3,
      gp.selection: tournament, gp.tune_top: 2, gp.tune_simulations: 8000, fitness.weights.fall: 3.0}
vary: fitness.weights.early
values: [1.0]
seeds: [2, 3, 4, 5, 1]
