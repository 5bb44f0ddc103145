# The calibrated SimpleSoccer (calibrated.yaml, written by `trainer calibrate`) for one attack
# against a goalkeeper and defenders (trainer/configs/opponents/): an episode ends at its first
# goal, with the ball out of the field, or after 300 ticks, as the rcssserver episodes of
# keeper-defender.yaml do.
field:
  length: 105
  width: 69
  goal_width: 15
  centre_circle_radius: 9.15
vision:
  angle: 120.0
  length: 171
  close_distance: 3.00
actions:
  kickable_distance: 1.075
  dash_cells_at_full_power: 1
  kick_cells_at_full_power: 37
  kick_speed_at_full_power: 2.279
  ball_decay: 0.941
  dash_speed_by_power: true
  robocup_emulation: true
  turn_limit_running: 57.5
game:
  tick_limit: 300             # keeper-defender.yaml's max_cycles
  inactivity_ticks: 100       # its idle_cycles
  goal_target: 1              # one attack
  ball_start: centre_spot     # (the episode places the ball itself)
  reset_players_after_goal: start
  ball_out_ends: true
