# Thesis 4.7.4.3: roulette-wheel selection, the control of the selection sweep.
base: table5.yaml
name: selection-roulette
trials: 10
