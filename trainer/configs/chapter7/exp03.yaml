# Thesis Table 19, experiment 3: the landscape of chapter 6's ha2/exp07 (5 walks of 100,000 steps).
base: ../chapter6/ha2/exp07.yaml
name: walk-exp03
