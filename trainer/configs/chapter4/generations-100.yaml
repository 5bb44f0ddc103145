# Thesis 4.7.4.6: 10 trials of 100 generations, no early stop; also the GA side of the
# random-search comparison of 4.7.5 (100 x 200 = 20,000 evaluations per trial).
base: table5.yaml
name: generations-100
trials: 10
ga:
  generations: 100
  target_fitness: 0
