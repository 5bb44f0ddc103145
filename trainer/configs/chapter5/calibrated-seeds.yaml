# Seeds for the RoboCup GA, evolved in the calibrated SimpleSoccer (simplesoccer/config/calibrated.yaml,
# written by `trainer calibrate`): the Table 5 GA, one-metre cells with the RoboCup membership
# functions, Eq 6 as on rcssserver and the thesis's Random Turn default of its RoboCup player,
# so that what evolves here is scored as the seeded RoboCup run will score it.
#   trainer evolve --config trainer/configs/chapter5/calibrated-seeds.yaml
base: ../chapter4/table5.yaml
name: calibrated-seeds
fitness:
  function: robocup            # Equation 6, as on rcssserver
  games: 3                     # a champion must score from more than one lucky start
player:
  default_action: hunt3        # Random Turn, as the thesis's RoboCup player (table7.yaml)
  membership: ../../../rulesets/membership/robocup.yaml   # a cell is a metre
simulator: ../../../simplesoccer/config/calibrated.yaml
