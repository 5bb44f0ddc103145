# Thesis 4.7.4.2: population size at equal evaluations (10,000 per trial): 500 x 20 generations.
base: table5.yaml
name: population-500
trials: 10
ga:
  population: 500
  generations: 20
