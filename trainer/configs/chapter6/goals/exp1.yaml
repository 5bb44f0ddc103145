# Thesis Table 14, experiment 1: goals-only fitness, base skills, no Hunt consequent, no default action.
base: ../none/exp01.yaml
name: goals-exp1
fitness:
  function: goals
