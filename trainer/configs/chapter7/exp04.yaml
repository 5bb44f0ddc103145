# Thesis Table 19, experiment 4: the landscape of chapter 6's ha2/exp01 (5 walks of 100,000 steps).
base: ../chapter6/ha2/exp01.yaml
name: walk-exp04
