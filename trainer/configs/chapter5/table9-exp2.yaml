# Thesis Table 9, experiment 2: 20 unique seeds, 3 copies of each (60 of 200), the rest random.
#   trainer evolve --config trainer/configs/chapter5/table9-exp2.yaml --seed-from RUN_FOLDERS_OR_RULE_FILES
base: table7.yaml
name: table9-exp2
seeding:
  copies: 3
