# Thesis Table 19, experiment 7: the landscape of chapter 6's none-hunt/exp07 (5 walks of 100,000 steps).
base: ../chapter6/none-hunt/exp07.yaml
name: walk-exp07
