# GP-97 §4 summary: is M=250, G=30, Pc=80 % as good as Table 1 (M=400, G=50, Pc=90 %) at half the cost?
name: table1_vs_tuned
base: ../lamp_hop_table1.yaml
vary: parameters
values:
  - {label: table1, set: {gp.population: 400, gp.generations: 50, gp.crossover_rate: 0.9}}
  - {label: tuned, set: {gp.population: 250, gp.generations: 30, gp.crossover_rate: 0.8}}
seeds: [1, 2, 3, 4, 5]
