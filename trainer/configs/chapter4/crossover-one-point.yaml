# Thesis 4.7.4.4: one-point cut and splice, the control of the crossover sweep.
base: table5.yaml
name: crossover-one-point
trials: 10
