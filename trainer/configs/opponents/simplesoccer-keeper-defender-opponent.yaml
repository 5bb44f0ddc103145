# simplesoccer-keeper-defender.yaml with Opponent premises: the rules may also read where the
# nearest opponent is ("if Opponent is Near and Opponent is Straight then ..."), so that an
# attacker can learn to go round the defender rather than into it.
#   trainer evolve --config trainer/configs/opponents/simplesoccer-keeper-defender-opponent.yaml --trials 20 --generations 25
base: simplesoccer-keeper-defender.yaml
name: simplesoccer-keeper-defender-opponent
player:
  opponent_premise: true
