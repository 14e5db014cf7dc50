# Reduced grid, 5 seeds: tournament 6 against fitness-proportionate selection.
name: selection_seeds
base: ../lamp_hop_table1.yaml
set: {gp.population: 300, gp.generations: 30, cases.count: 3, gp.crossover_rate: 0.9}
vary: gp.selection
values:
  - {label: proportionate, set: {gp.selection: proportionate}}
  - {label: tournament 6, set: {gp.selection: tournament, gp.tournament_size: 6}}
seeds: [1, 2, 3, 4, 5]
