# Thesis Table 14, experiment 2: goals-only fitness, base skills, Hunt consequent (and Visible), no default action.
base: ../none-hunt/exp01.yaml
name: goals-exp2
fitness:
  function: goals
