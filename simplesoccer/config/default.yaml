# SimpleSoccer defaults: thesis chapters 4-5 (Tables 4 and 5), 135 degree / 15 cell vision.
# Every key is optional; a missing key keeps the value shown here. Unknown keys are errors.
field:
  length: 61                  # playing-area columns, West to East (odd; thesis 31 x 61)
  width: 31                   # playing-area rows, North to South (odd)
  goal_width: 7               # goal-mouth rows (odd): rcssserver's 14.02 m of 68 m, scaled to 31 rows
  centre_circle_radius: 5.0   # cells (Euclidean from the centre spot): rcssserver's 9.15 m of 105 m
vision:
  angle: 135.0                # degrees at the player's vertex of the view diamond, in (0, 180)
  length: 15.0                # cells from the player to the far vertex of the diamond
  close_distance: 0.0         # objects this close (cells) are seen in any direction; 0: none
actions:
  kickable_distance: 1.5      # the ball is kickable within this Euclidean cell distance (1.5 = 3x3 block)
  dash_cells_at_full_power: 5 # cells a 100% dash travels (one per tick); cells = ceil(power% * this)
  kick_cells_at_full_power: 25 # cells a 100% kick sends the ball (one per tick); about rcssserver's 45 m
  kick_speed_at_full_power: 1.0 # cells per tick a 100% kick starts the ball at (a cell at a time)
  ball_decay: 1.0             # share of its speed a rolling ball keeps each tick (1: no slowing)
  dash_speed_by_power: false  # true: a dash runs at power% of a cell per tick, as rcssserver's
                              # speed follows dash power; false: a cell per tick at any power
  kick_adds_to_roll: false    # true: a kick adds power% of kick_speed_at_full_power to the ball's
                              # roll, as rcssserver's adds to its velocity, and the ball rolls until
                              # its speed decays away; false: every kick starts it afresh at full
                              # speed, power setting only how far (written out only when true)
  robocup_emulation: false    # true: the simulator's dash and kick ignore their direction and go
                              # straight ahead, like rcssserver 7's. The fuzzy player's RoboCup
                              # emulation (thesis Table 2: the Dash and Kick actions go straight)
                              # is its skill set's mode, so its hand-coded skills can still aim.
  turn_limit_running: 180.0   # degrees a player can turn in the tick after it moved a cell
                              # (rcssserver's inertia turns a runner less); 180: no limit
game:
  tick_limit: 1000            # the game ends after this many ticks
  inactivity_ticks: 100       # ... or after this many ticks with no player movement, turn or kick (0 = off)
  goal_target: 10             # ... or when a team has scored this many goals (0 = no target)
  kick_off: west              # team that kicks off first: west or east (after a goal: the team conceding)
  ball_start: random_centre_line  # random_centre_line (thesis 4.6.1 trials) or centre_spot
  reset_players_after_goal: false # true: players are placed at random again, as at the start, after
                              # each goal; start: back to the cells they started the game in
  ball_out_ends: false        # true: the ball hitting a wall (leaving the field) ends the game, as on
                              # rcssserver (thesis Table 8); false: it stops dead there
