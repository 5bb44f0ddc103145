# Thesis 4.7.5: random search, 40 fresh random populations of 500 (20,000 evaluations per
# trial, as many as generations-100.yaml), no selection or breeding.
base: table5.yaml
name: random-search
trials: 10
ga:
  population: 500
  generations: 40
  target_fitness: 0
  random_search: true
