# Thesis 4.7.4.1: maximum chromosome length 50 genes (the control, Table 5, has 64).
# The lengths the thesis tried are lost with its Figures 35-36; these bracket its 50-75 optimum.
base: table5.yaml
name: length-50
trials: 10
ga:
  max_length: 50
