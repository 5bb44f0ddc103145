# keeper-defender.yaml with Opponent premises (simplesoccer-keeper-defender-opponent.yaml), for
# playing and refining its rule sets on rcssserver.
base: keeper-defender.yaml
name: keeper-defender-opponent
player:
  opponent_premise: true
