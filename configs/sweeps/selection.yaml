# GP-97 Figure 7: selection method, M=300, G=30, Nfc=3, Pc=90 %.
name: selection
base: ../lamp_hop_table1.yaml
set: {gp.population: 300, gp.generations: 30, cases.count: 3, gp.crossover_rate: 0.9}
vary: gp.selection
values:
  - {label: proportionate, set: {gp.selection: proportionate}}
  - {label: tournament 2, set: {gp.selection: tournament, gp.tournament_size: 2}}
  - {label: tournament 4, set: {gp.selection: tournament, gp.tournament_size: 4}}
  - {label: tournament 6, set: {gp.selection: tournament, gp.tournament_size: 6}}
  - {label: tournament 10, set: {gp.selection: tournament, gp.tournament_size: 10}}
  - {label: tournament 20, set: {gp.selection: tournament, gp.tournament_size: 20}}
seeds: [1]
