# Thesis Figures 53-54 on the task against helios-base's goalkeeper and defender, at a size a
# 2-core machine runs in minutes: 3 trials of 5 generations of 60, the first population wholly
# seeded with the bests of a SimpleSoccer run of the same task (20 seeds, 3 copies each). Its
# unseeded twin is compare-random.yaml; same seeds otherwise.
#   trainer evolve --config trainer/configs/opponents/simplesoccer-keeper-defender.yaml --out runs/ss-kd
#   trainer evolve --config trainer/configs/opponents/compare-seeded.yaml --seed-from runs/ss-kd --out runs/kd-seeded
#   trainer evolve --config trainer/configs/opponents/compare-random.yaml --out runs/kd-random
#   trainer compare runs/kd-random runs/kd-seeded --out runs/kd-figures
base: keeper-defender.yaml
name: compare-seeded
trials: 3
ga:
  population: 60
seeding:
  copies: 3
player:
  membership: ../../../rulesets/membership/robocup.yaml   # as the SimpleSoccer seeds, so they play alike
