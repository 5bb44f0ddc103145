# The unseeded RoboCup control of thesis 4.6.3: Table 5 settings (20 trials of 25 generations of
# 200, random first populations) on rcssserver with the Table 8 episode rules and Eq 6.
base: table7.yaml
name: unseeded
trials: 20
ga:
  generations: 25
