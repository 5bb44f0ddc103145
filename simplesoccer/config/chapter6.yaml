# SimpleSoccer as in thesis chapters 6-7: native commands and a reduced field of vision.
# Keys not listed keep the defaults of default.yaml (see there for every key's meaning).
field:
  length: 61                  # playing-area columns
  width: 31                   # playing-area rows
vision:
  angle: 90.0                 # degrees at the player's vertex of the view diamond (thesis 6.3)
  length: 5.0                 # cells to the far vertex of the diamond (thesis 6.3)
actions:
  robocup_emulation: false    # native mode: dash and kick take a direction relative to facing
game:
  tick_limit: 1000            # ticks per game
  inactivity_ticks: 100       # ticks without player movement, turn or kick that end the game
  goal_target: 0              # no goal target in chapters 6-7 (THESIS-RESULTS 1.6, Table 12)
