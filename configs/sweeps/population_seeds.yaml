# Reduced grid, 5 seeds: does population under 200 fail to converge?
name: population_seeds
base: ../lamp_hop_table1.yaml
set: {gp.generations: 35, cases.count: 3, gp.crossover_rate: 0.9}
vary: gp.population
values: [50, 100, 200, 300]
seeds: [1, 2, 3, 4, 5]
