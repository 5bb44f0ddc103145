# keeper-defender.yaml with the goalkeeper alone: one attacker against helios-base's goalkeeper.
#   trainer play --config trainer/configs/opponents/keeper.yaml --ruleset FILE --games 200
base: keeper-defender.yaml
name: keeper
opposition:
  defenders: 0
