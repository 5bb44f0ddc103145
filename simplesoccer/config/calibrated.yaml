# SimpleSoccer calibrated to rcssserver, written by `trainer calibrate` from 9568 cycles of scripted play
# on rcssserver-19.0.0 with the options of server-configs/training.options. A cell is one metre, so the RoboCup membership functions (metres) serve both
# worlds; a tick is the time a full-power runner takes to cross one cell (1.009 m per cycle measured).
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
  dash_cells_at_full_power: 1 # measured: one dash 100 from rest carries the player 1.01 m
  kick_cells_at_full_power: 37 # measured: a kick 100 rolls the ball 37.1 m (mean over the kickable range)
  kick_speed_at_full_power: 2.279 # measured: a kick 100's first step, 2.298 m per cycle
  ball_decay: 0.941           # measured: the rolling ball keeps 0.940 of its speed each cycle
  dash_speed_by_power: true   # measured: dashing every cycle at power 50 runs 0.501 m per cycle, at 100 1.009
  robocup_emulation: true     # the player's dash and kick go straight ahead, as on rcssserver
  turn_limit_running: 57.5    # measured: (turn 180) turns a player this far right after dashing ((turn 90) at rest: 88.4)
game:
  tick_limit: 1210            # the experiment's 1200 cycles
  inactivity_ticks: 101       # the experiment's 100 idle cycles
  goal_target: 10             # the experiment's target goals
  ball_start: centre_spot     # our RoboCup episodes place the ball on the centre spot
  reset_players_after_goal: start # ... and the player back on its start spot after a goal
  ball_out_ends: true         # the ball leaving the field ends the episode (Table 8)
# Measured, by power (SimpleSoccer scales dash speed and kick distance with power in proportion;
# a kick's ball starts at the full kick's first step whatever the power):
# one dash from rest (distance until the player stops; speed when dashing every cycle):
#   power 20: 0.20 m, speed 0.198 m/cycle
#   power 35: 0.36 m, speed 0.350 m/cycle
#   power 50: 0.49 m, speed 0.501 m/cycle
#   power 65: 0.65 m, speed 0.646 m/cycle
#   power 80: 0.80 m, speed 0.797 m/cycle
#   power 100: 1.01 m, speed 1.009 m/cycle
# one kick (distance the ball rolls, first step), the ball straight ahead:
#   power 20: 7.69 m, first step 0.465 m/cycle
#   power 35: 13.72 m, first step 0.813 m/cycle
#   power 50: 18.97 m, first step 1.158 m/cycle
#   power 65: 25.39 m, first step 1.513 m/cycle
#   power 80: 30.51 m, first step 1.844 m/cycle
#   power 100: 37.13 m, first step 2.298 m/cycle
