# Thesis 4.7.4.2: population size at equal evaluations (10,000 per trial): 200 x 50 generations.
base: table5.yaml
name: population-200
trials: 10
ga:
  population: 200
  generations: 50
