# SimpleSoccer calibrated to rcssserver, written by `trainer calibrate` from 9562 cycles of scripted play
# on rcssserver-19.0.0 with the options of server-configs/training.options. A cell is one metre, so the RoboCup membership functions (metres) serve both
# worlds; a tick is the time a full-power runner takes to cross one cell (0.998 m per cycle measured).
# Run `trainer calibrate --out FILE` again to re-measure, e.g. for another server version or options.
field:
  length: 105                 # rcssserver's pitch is 105 x 68 m (fixed in the server)
  width: 69                   # 68 m, rounded up to an odd number of one-metre rows
  goal_width: 15              # measured: rolled shots count up to 6.875 m off the centre (13.75 m, rounded up to odd)
  centre_circle_radius: 9.15  # rcssserver's 9.15 m
vision:
  angle: 120.0                # measured: a ball 10 m away is seen up to 60.0 degrees either side
  length: 171                 # measured: seen 100 m straight ahead (the farthest tried), so the diamond holds the cone out to the pitch's 125.1 m diagonal
  close_distance: 3.00        # measured: a ball behind the player is still perceived this close
actions:
  kickable_distance: 1.075    # measured: the farthest ball straight ahead that a kick moves, in metres
  dash_cells_at_full_power: 1 # measured: one dash 100 from rest carries the player 0.99 m
  kick_cells_at_full_power: 38 # measured: a kick 100 rolls the ball 38.0 m (mean over the kickable range)
  kick_speed_at_full_power: 2.277 # measured: a kick 100's first step, 2.272 m per cycle
  ball_decay: 0.940           # measured: the rolling ball keeps 0.940 of its speed each cycle
  speed_by_power: true        # measured: dashing every cycle at power 50 runs 0.500 m per cycle, at 100 0.998; kicks as listed below
  robocup_emulation: true     # the player's dash and kick go straight ahead, as on rcssserver
  turn_limit_running: 60.2    # measured: (turn 180) turns a player this far right after dashing ((turn 90) at rest: 89.4)
game:
  tick_limit: 1198            # the experiment's 1200 cycles
  inactivity_ticks: 100       # the experiment's 100 idle cycles
  goal_target: 10             # the experiment's target goals
  ball_start: centre_spot     # our RoboCup episodes place the ball on the centre spot
  reset_players_after_goal: start # ... and the player back on its start spot after a goal
  ball_out_ends: true         # the ball leaving the field ends the episode (Table 8)
# Measured, by power (SimpleSoccer scales speeds and distances with power in proportion):
# one dash from rest (distance until the player stops; speed when dashing every cycle):
#   power 20: 0.20 m, speed 0.201 m/cycle
#   power 35: 0.35 m, speed 0.351 m/cycle
#   power 50: 0.50 m, speed 0.500 m/cycle
#   power 65: 0.65 m, speed 0.648 m/cycle
#   power 80: 0.79 m, speed 0.798 m/cycle
#   power 100: 0.99 m, speed 0.998 m/cycle
# one kick (distance the ball rolls, first step), the ball straight ahead:
#   power 20: 7.66 m, first step 0.458 m/cycle
#   power 35: 13.36 m, first step 0.815 m/cycle
#   power 50: 19.14 m, first step 1.167 m/cycle
#   power 65: 25.04 m, first step 1.502 m/cycle
#   power 80: 30.69 m, first step 1.821 m/cycle
#   power 100: 38.01 m, first step 2.272 m/cycle
