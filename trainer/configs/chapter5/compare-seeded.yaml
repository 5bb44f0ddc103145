# Thesis Figures 53 and 54 at a scale for a 2-core machine: 3 trials of 5 generations of 60,
# the first population holding 20 SimpleSoccer champions once each (a third of it, as Table 9
# experiment 2 with 60 of 200). Its unseeded twin is compare-random.yaml; same seeds otherwise.
#   trainer evolve --config trainer/configs/chapter5/compare-seeded.yaml --seed-from RUN_FOLDER
# Unlike the thesis (Random Turn on rcssserver), the player keeps the Goto Ball default its
# SimpleSoccer seeds were evolved with (Table 5), so whole rule sets can transfer.
base: table7.yaml
name: compare-seeded
trials: 3
ga:
  population: 60
  target_fitness: 0            # run all 5 generations: with Goto Ball even random rule sets reach 10 goals
player:
  default_action: hunt1
