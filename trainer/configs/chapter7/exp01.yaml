# Thesis Table 19, experiment 1: the landscape of chapter 6's ha1/exp07 (5 walks of 100,000 steps).
base: ../chapter6/ha1/exp07.yaml
name: walk-exp01
