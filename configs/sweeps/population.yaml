# GP-97 Figure 5: population size, G=35, Nfc=3, Pc=90 %, one seed as in the paper.
name: population
base: ../lamp_hop_table1.yaml
set: {gp.generations: 35, cases.count: 3, gp.crossover_rate: 0.9}
vary: gp.population
values: [10, 50, 100, 150, 200, 300, 400, 500, 600, 700]
seeds: [1]
