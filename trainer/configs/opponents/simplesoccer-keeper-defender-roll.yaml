# simplesoccer-keeper-defender.yaml in the SimpleSoccer with rcssserver's kick (a kick adds to the
# ball's roll: simplesoccer/config/opposition-roll.yaml), where SimpleSoccer's soft shots no
# longer beat the goalkeeper as they do not on rcssserver (docs/results/opponent-premise.md):
#   trainer evolve --config trainer/configs/opponents/simplesoccer-keeper-defender-roll.yaml --trials 20 --generations 25
base: simplesoccer-keeper-defender.yaml
name: simplesoccer-keeper-defender-roll
simulator: ../../../simplesoccer/config/opposition-roll.yaml
