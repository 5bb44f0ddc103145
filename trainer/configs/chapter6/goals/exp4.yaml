# Thesis Table 14, experiment 4: goals-only fitness, all skills, default action Hunt 1.
base: ../ha1/exp07.yaml
name: goals-exp4
fitness:
  function: goals
