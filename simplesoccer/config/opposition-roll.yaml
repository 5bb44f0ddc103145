# opposition.yaml with rcssserver's kick: a kick adds power% of a full kick's speed to the ball's
# roll (kick_adds_to_roll), so that a soft shot is slow and the goalkeeper gets across to it
# (docs/results/opponent-premise.md). The controllers' fit is the same here.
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
  kick_adds_to_roll: true
  robocup_emulation: true
  turn_limit_running: 57.5
game:
  tick_limit: 300             # keeper-defender.yaml's max_cycles
  inactivity_ticks: 100       # its idle_cycles
  goal_target: 1              # one attack
  ball_start: centre_spot     # (the episode places the ball itself)
  reset_players_after_goal: start
  ball_out_ends: true
