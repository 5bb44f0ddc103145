# Thesis 4.7.4.4: two-point cut and splice (control: one point).
base: table5.yaml
name: crossover-two-point
trials: 10
ga:
  crossover: two_point
