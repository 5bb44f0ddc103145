# Thesis 4.7.4.5: mutation rate 20% (control 10%; the thesis found 15% best).
base: table5.yaml
name: mutation-20
trials: 10
ga:
  mutation_rate: 0.20
