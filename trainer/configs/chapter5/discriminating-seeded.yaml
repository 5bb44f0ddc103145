# Thesis Figures 53 and 54 on a task that tells seeds from chance. The thesis's own RoboCup
# player (table7.yaml: Random Turn when no rule fires, Eq 6, the Table 8 episodes) hardly ever
# finds the ball with a random rule set, so a random first population scores almost nothing,
# while rule sets evolved for the same player in the calibrated SimpleSoccer do score. The first
# population is wholly seeded, as Table 9 experiment 4 (200 of 200): the 20 trial bests of a
# calibrated-seeds.yaml run, 3 copies each, 60 in all. 5 trials of 5 generations; its unseeded
# twin is discriminating-random.yaml, the same in everything else, run seed included.
#   trainer evolve --config trainer/configs/chapter5/calibrated-seeds.yaml --out runs/calibrated-seeds
#   trainer evolve --config trainer/configs/chapter5/discriminating-seeded.yaml --seed-from runs/calibrated-seeds --out runs/seeded
#   trainer evolve --config trainer/configs/chapter5/discriminating-random.yaml --out runs/random
#   trainer compare runs/random runs/seeded --out runs/figures-53-54
base: table7.yaml
name: discriminating-seeded
trials: 5
ga:
  population: 60
  target_fitness: 0            # all 5 generations in every trial, so that the curves compare
seeding:
  copies: 3
