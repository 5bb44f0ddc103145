# Thesis Table 9, experiment 1: 20 unique seeds, 1 copy of each (20 of 200), the rest random.
#   trainer evolve --config trainer/configs/chapter5/table9-exp1.yaml --seed-from RUN_FOLDERS_OR_RULE_FILES
base: table7.yaml
name: table9-exp1
seeding:
  copies: 1
