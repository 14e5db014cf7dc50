# Reduced grid, 5 seeds: Pc 10 % against 80 %.
name: crossover_seeds
base: ../lamp_hop_table1.yaml
set: {gp.population: 300, gp.generations: 30, cases.count: 3, gp.selection: tournament, gp.tournament_size: 6}
vary: gp.crossover_rate
values: [0.1, 0.8]
seeds: [1, 2, 3, 4, 5]
