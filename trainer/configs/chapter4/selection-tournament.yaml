# Thesis 4.7.4.3: tournament selection, size 2, selector 0.75 (control: roulette wheel).
base: table5.yaml
name: selection-tournament
trials: 10
ga:
  selection: tournament
  tournament_size: 2
  tournament_selector: 0.75
