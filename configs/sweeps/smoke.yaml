# A sweep that runs in well under a minute: for the tests and for trying the tools.
name: smoke
base: ../lamp_hop_quick_scratch.yaml
set: {gp.generations: 3, cases.count: 2, task.duration: 0.5, output.plots: false, workers: 1}
vary: gp.population
values: [6, 12]
seeds: [1, 2]
