# GP-97 Figure 8: crossover rate, M=300, G=30, Nfc=3, tournament 6.
name: crossover
base: ../lamp_hop_table1.yaml
set: {gp.population: 300, gp.generations: 30, cases.count: 3, gp.selection: tournament, gp.tournament_size: 6}
vary: gp.crossover_rate
values: [0.0, 0.1, 0.5, 0.7, 0.8, 0.9, 1.0]
seeds: [1]
