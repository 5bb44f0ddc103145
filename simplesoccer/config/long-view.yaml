# The default SimpleSoccer settings with a 40-cell view length: from anywhere on the centre line
# a player facing the goal it attacks sees it (31 cells away along the field). The rule set the
# thesis prints in section 4.7.6.2 needs that to score in our SimpleSoccer: its first rule
# dribbles toward the goal whenever the ball is kickable, which it cannot do while the goal is
# out of view. Only the view length differs from default.yaml.
vision:
  length: 40.0
