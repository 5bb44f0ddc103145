# Thesis Table 19, experiment 14: the landscape of chapter 6's goals/exp1 (5 walks of 100,000 steps).
base: ../chapter6/goals/exp1.yaml
name: walk-exp14
