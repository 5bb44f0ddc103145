# Thesis 4.7.4.5: mutation rate 5% (control 10%; the thesis found 15% best).
base: table5.yaml
name: mutation-5
trials: 10
ga:
  mutation_rate: 0.05
