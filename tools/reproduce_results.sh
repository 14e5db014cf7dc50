#!/usr/bin/env bash
# Reproduce the sweeps behind docs/results.md, in the order they were run here.
#
#   bash tools/reproduce_results.sh [OUT]      (default OUT: runs/sweeps)
#
# Resumable: run it again after a stop and finished runs are skipped, an
# interrupted run goes on from its checkpoint. Each sweep ends with its plots and
# the held-out evaluation of its runs.
# The sweeps up to levers_selection are about 17 hours of one core as timed here (the
# wall_s of every run in the summary tables); the later ones about 12 more (the two
# 60,000-case recipe arms alone 5 hours), and the recipe's two arms (recipe_pace on pybullet, 5 seeds;
# recipe_mujoco, the recipe itself, 15 seeds) about 3 and 9 more, so about 20 hours on 2 cores in all;
# then the hops: the pilot and the recipe on hop_flight from random trees (flight_pilot, flight_recipe),
# and the hop recipe over seeds 1-15 (hop_recipe, about 12 min a run on 2 workers).
# `luxogp sweep --scheduler ADDR`
# spreads a sweep over a Dask cluster instead. Several copies of this script can
# run at once on one OUT (say one per core, with WORKERS=1): they share the runs.
set -euo pipefail
out=${1:-runs/sweeps}
sweeps=(${SWEEPS:-selection crossover generations population table1_vs_tuned rest_time phase population_seeds selection_seeds crossover_seeds levers_lexicase levers_tune levers_selection levers_tune_more levers_islands levers_goal_sensor levers_downsampled recipe_ds60k recipe_ds60k_fall recipe_pace recipe_mujoco keyframes_seeds flight_pilot flight_recipe hop_recipe})
for name in "${sweeps[@]}"; do
  echo "== $name"
  luxogp sweep "configs/sweeps/$name.yaml" --out "$out/$name" ${WORKERS:+--workers "$WORKERS"}
  luxogp plot "$out/$name"
  luxogp plot "$out/$name" --column best_final_fitness
  luxogp plot "$out/$name" --best-of-run
  luxogp evaluate "$out/$name"  # every run's best on the 20 held-out goals: heldout.csv, heldout.png
done
