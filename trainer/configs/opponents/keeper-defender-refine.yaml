# keeper-defender.yaml for refining seeds on rcssserver (thesis chapter 5): each generation's ten
# fittest are evaluated 8 times in all (40 episodes) and their mean stands, so that the run's
# best is not the luckiest of 2,000 noisy 5-episode evaluations (docs/results/defender-model.md).
#   trainer evolve --config trainer/configs/opponents/simplesoccer-keeper-defender.yaml --trials 20 \
#     --generations 25 --out runs/ss-kd
#   trainer evolve --config trainer/configs/opponents/keeper-defender-refine.yaml --seed-from runs/ss-kd
base: keeper-defender.yaml
name: keeper-defender-refine
trials: 1
ga:
  generations: 10
  leaders: 10
  leader_evaluations: 8
