# Thesis Table 9, experiment 4: 20 unique seeds, 10 copies of each (200 of 200), the rest random.
#   trainer evolve --config trainer/configs/chapter5/table9-exp4.yaml --seed-from RUN_FOLDERS_OR_RULE_FILES
base: table7.yaml
name: table9-exp4
seeding:
  copies: 10
