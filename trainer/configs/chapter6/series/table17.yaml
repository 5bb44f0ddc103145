# Thesis Table 17: the four Table 14 experiments under goals-only and composite fitness.
name: table17
rows:
  - label: goals-only
    experiments: [../goals/exp1.yaml, ../goals/exp2.yaml, ../goals/exp3.yaml, ../goals/exp4.yaml]
  - label: composite
    experiments: [../none/exp01.yaml, ../none-hunt/exp01.yaml, ../none/exp07.yaml, ../ha1/exp07.yaml]
