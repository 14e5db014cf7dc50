# Does phasing the style terms in lead evolution into falling lunges?
# GP-97 phases the style terms in (phi = sqrt(g / (G - 1))), so the first
# generations are judged on the main goal alone, where a lunge that falls near
# the X scores well; 'constant' judges every generation at full style weight.
# The tuned parameters, 5 seeds; the sqrt runs are the tuned runs of table1_vs_tuned.
name: phase
base: ../lamp_hop_tuned.yaml
vary: fitness.phase
values: [sqrt, constant]
seeds: [1, 2, 3, 4, 5]
