# Membership functions for RoboCup (rcssserver): distances in metres, directions in degrees
# relative to the facing direction (negative = left, positive = right, as rcssserver reports
# them), power in percent of the server's maximum.
#
# The thesis's Figure 25, which drew the sets it used, is lost; these shapes are our choice.
# Each set is a trapezoid [a, b, c, d]: 0 outside (a, d), rising to 1 on [b, c]; a triangle has
# b == c and the outermost sets are shoulders. Neighbouring sets cross at 0.5 (each point of a
# range belongs to at most two sets, with memberships adding to 1), so every crisp input
# fuzzifies to something and no set is redundant.
#
# Distance: rcssserver reports objects across the whole 105 x 68 m field, so the sets grow
# roughly geometrically from the kickable distance (At: about 1.1 m, the kickable margin plus
# player and ball sizes) to the far end of the field.
distance:
  range: [0, 130]         # the field's diagonal is 125 m
  sets:
    At:            [0, 0, 1, 2]
    VeryNear:      [1, 2, 2, 4]
    Near:          [2, 4, 4, 8]
    SlightlyNear:  [4, 8, 8, 15]
    MediumDistant: [8, 15, 15, 25]
    SlightlyFar:   [15, 25, 25, 40]
    Far:           [25, 40, 40, 60]
    VeryFar:       [40, 60, 130, 130]

# Direction: fine near straight ahead, where the view cone is (90 degrees wide by default) and
# where steering matters; coarse behind the player, where only the goal's estimated direction
# can lie. Left180 and Right180 are "behind, over the left / right shoulder".
direction:
  range: [-180, 180]
  sets:
    Left180:       [-180, -180, -135, -90]
    VeryLeft:      [-135, -90, -90, -45]
    Left:          [-90, -45, -45, -20]
    SlightlyLeft:  [-45, -20, -20, 0]
    Straight:      [-20, 0, 0, 20]
    SlightlyRight: [0, 20, 20, 45]
    Right:         [20, 45, 45, 90]
    VeryRight:     [45, 90, 90, 135]
    Right180:      [90, 135, 180, 180]

# Power: seven evenly spaced sets over 0..100 percent, with short plateaus at the ends.
power:
  range: [0, 100]
  sets:
    VeryLow:       [0, 0, 5, 20]
    Low:           [5, 20, 20, 35]
    SlightlyLow:   [20, 35, 35, 50]
    MediumPower:   [35, 50, 50, 65]
    SlightlyHigh:  [50, 65, 65, 80]
    High:          [65, 80, 80, 95]
    VeryHigh:      [80, 95, 100, 100]

# TowardBall / TowardGoal consequent directions (thesis 6.3): a triangle centred on the
# target's current direction, as wide as Straight.
toward:
  half_width: 20
