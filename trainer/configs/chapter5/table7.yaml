# Thesis Tables 7 and 8: the seeded RoboCup trials of chapter 5, on rcssserver (needs RCSSSERVER
# or robocup.server). Seed the first population with the best rule sets of SimpleSoccer runs:
#   trainer evolve --config trainer/configs/chapter5/table7.yaml --seed-from runs/table5-... [--copies K]
# Without --seed-from the population is random. Table 7: the Table 5 GA with 5 generations,
# 10 trials; fitness Eq 6. Table 8: the episode rules under robocup.
base: ../chapter4/table5.yaml
name: table7
environment: robocup           # simplesoccer | robocup
trials: 10
ga:
  generations: 5
fitness:
  function: robocup            # Equation 6: 1 - kicks / (2 ticks) without a goal
player:
  default_action: hunt3        # the thesis's RoboCup player turned at random when no rule fired
  membership: default          # rulesets/membership/robocup.yaml (metres)
robocup:
  server: env                  # env ($RCSSSERVER) or the path of an rcssserver binary
  servers: 0                   # servers in parallel; 0: one per core
  options: default             # default (server-configs/training.options) or a file
  target_goals: 10             # Table 8: target fitness 0.05
  max_cycles: 1200             # Table 8: 120 s of game time
  idle_cycles: 100             # Table 8: 10 s without a kick, dash or turn
  ball_out_ends: true          # Table 8: the ball out of play ends the game
  watchdog_ms: 1500            # a server silent this long is restarted, its episode played again
