# Thesis 4.7.4.3: elitist selection, 5% retained unchanged; the rest bred from roulette-wheel parents.
base: table5.yaml
name: selection-elitist
trials: 10
ga:
  selection: elitist
  elite_retention: 0.05
