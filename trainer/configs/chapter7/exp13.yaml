# Thesis Table 19, experiment 13: the landscape of chapter 6's goals/exp2 (5 walks of 100,000 steps).
base: ../chapter6/goals/exp2.yaml
name: walk-exp13
