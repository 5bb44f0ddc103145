# Thesis 4.7.4.2: population size at equal evaluations (10,000 per trial): 50 x 200 generations.
base: table5.yaml
name: population-50
trials: 10
ga:
  population: 50
  generations: 200
