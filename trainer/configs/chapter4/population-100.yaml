# Thesis 4.7.4.2: population size at equal evaluations (10,000 per trial): 100 x 100 generations.
base: table5.yaml
name: population-100
trials: 10
ga:
  population: 100
  generations: 100
