# Thesis Table 19, experiment 10: the landscape of chapter 6's none/exp01 (5 walks of 100,000 steps).
base: ../chapter6/none/exp01.yaml
name: walk-exp10
