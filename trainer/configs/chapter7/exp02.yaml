# Thesis Table 19, experiment 2: the landscape of chapter 6's ha1/exp01 (5 walks of 100,000 steps).
base: ../chapter6/ha1/exp01.yaml
name: walk-exp02
