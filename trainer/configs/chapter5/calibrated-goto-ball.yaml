# The calibrated SimpleSoccer of calibrated-seeds.yaml with the Table 5 player's Goto Ball default
# instead of Random Turn: random rule sets then reach the ball and play, which is the harder test
# of `trainer correlate` (thesis 4.7.3):
#   trainer correlate --config trainer/configs/chapter5/calibrated-goto-ball.yaml \
#     --baseline trainer/configs/chapter4/table5.yaml --random 60 --games 20
base: calibrated-seeds.yaml
name: calibrated-goto-ball
player:
  default_action: hunt1        # Goto Ball (Table 5, compare-seeded.yaml)
