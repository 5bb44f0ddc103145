# Thesis Table 19, experiment 6: the landscape of chapter 6's ha3/exp01 (5 walks of 100,000 steps).
base: ../chapter6/ha3/exp01.yaml
name: walk-exp06
