# keeper.yaml in SimpleSoccer: the goalkeeper alone (see simplesoccer-keeper-defender.yaml).
base: simplesoccer-keeper-defender.yaml
name: simplesoccer-keeper
opposition:
  defenders: 0
