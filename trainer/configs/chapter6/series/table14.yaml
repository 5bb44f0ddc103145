# Thesis Table 14 (section 6.6): goals-only fitness. The scoring table written beside it is
# the thesis's Table 15.
name: table14
rows:
  - label: goals-only
    experiments: [../goals/exp1.yaml, ../goals/exp2.yaml, ../goals/exp3.yaml, ../goals/exp4.yaml]
