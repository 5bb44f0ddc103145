# Thesis Table 19, experiment 9: the landscape of chapter 6's none/exp07 (5 walks of 100,000 steps).
base: ../chapter6/none/exp07.yaml
name: walk-exp09
