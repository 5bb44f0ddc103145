# Thesis Table 19, experiment 11: the landscape of chapter 6's goals/exp4 (5 walks of 100,000 steps).
base: ../chapter6/goals/exp4.yaml
name: walk-exp11
