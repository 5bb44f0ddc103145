# Thesis 4.7.4.2: population size at equal evaluations (10,000 per trial): 400 x 25 generations.
base: table5.yaml
name: population-400
trials: 10
ga:
  population: 400
  generations: 25
