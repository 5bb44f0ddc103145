# Thesis Table 19, experiment 12: the landscape of chapter 6's goals/exp3 (5 walks of 100,000 steps).
base: ../chapter6/goals/exp3.yaml
name: walk-exp12
