# Thesis Table 14, experiment 3: goals-only fitness, all skills, no Hunt consequent, no default action.
base: ../none/exp07.yaml
name: goals-exp3
fitness:
  function: goals
