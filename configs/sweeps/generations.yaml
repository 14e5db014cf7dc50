# GP-97 Figure 6: number of generations, M=300, Nfc=3, Pc=90 %.
name: generations
base: ../lamp_hop_table1.yaml
set: {gp.population: 300, cases.count: 3, gp.crossover_rate: 0.9}
vary: gp.generations
values: [10, 20, 30, 40, 50, 75, 100]
seeds: [1]
