# keeper-defender.yaml in SimpleSoccer: the same starts from the same seeds, on the calibrated
# grid (a cell is a metre, simplesoccer/config/opposition.yaml), with hand-written controllers
# in the places of helios-base's goalkeeper and defender (opposition.simplesoccer). Fast, for
# evolving the seeds of the rcssserver run (thesis chapter 5):
#   trainer evolve --config trainer/configs/opponents/simplesoccer-keeper-defender.yaml
#   trainer evolve --config trainer/configs/opponents/keeper-defender.yaml --seed-from runs/<that run>
base: keeper-defender.yaml
name: simplesoccer-keeper-defender
environment: simplesoccer
player:
  membership: ../../../rulesets/membership/robocup.yaml   # a cell is a metre
simulator: ../../../simplesoccer/config/opposition.yaml
