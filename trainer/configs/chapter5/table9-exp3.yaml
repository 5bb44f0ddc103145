# Thesis Table 9, experiment 3: 20 unique seeds, 5 copies of each (100 of 200), the rest random.
#   trainer evolve --config trainer/configs/chapter5/table9-exp3.yaml --seed-from RUN_FOLDERS_OR_RULE_FILES
base: table7.yaml
name: table9-exp3
seeding:
  copies: 5
