# Thesis Table 19, experiment 5: the landscape of chapter 6's ha3/exp07 (5 walks of 100,000 steps).
base: ../chapter6/ha3/exp07.yaml
name: walk-exp05
