# Thesis Table 19, experiment 8: the landscape of chapter 6's none-hunt/exp01 (5 walks of 100,000 steps).
base: ../chapter6/none-hunt/exp01.yaml
name: walk-exp08
