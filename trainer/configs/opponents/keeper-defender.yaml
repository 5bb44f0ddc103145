# One attacker against helios-base's goalkeeper and one of its defenders on rcssserver (issue 42,
# Half Field Offense's 1 against 2): each episode starts with the ball at the attacker's feet
# somewhere in their half and ends at a goal, the keeper's catch, the ball won by an opponent
# (held 5 cycles), out of play or back in our half, or after 300 cycles. Needs RCSSSERVER and
# HELIOS (tools/build-rcssserver, tools/build-helios).
#   trainer play --config trainer/configs/opponents/keeper-defender.yaml --ruleset FILE --games 200
#   trainer evolve --config trainer/configs/opponents/keeper-defender.yaml
base: ../chapter5/table7.yaml
name: keeper-defender
fitness:
  function: opposition         # goals first, then how near the ball came, a shot on target, not losing it
  games: 5
player:
  default_action: hunt1        # Goto Ball
  # Table 2's actions and Shoot: a kick at the goal where the goalkeeper is furthest from the way
  mode: emulation
  actions: [Turn, Dash, Kick, RunTowardGoal, RunTowardBall, GoToBall, KickTowardGoal, DribbleTowardGoal,
            Dribble, DoNothing, Shoot]
robocup:
  target_goals: 1              # an attack ends at its goal
  max_cycles: 300
  idle_cycles: 100
  ball_out_ends: true
opposition:
  start:
    region: [5, 30, -20, 20]   # x min, x max, y min, y max of the attacker's start (metres)
    ball: at_feet              # centre | at_feet | loose
  half_field: true             # the ball back in our half ends the attack
  defenders: 1                 # besides the goalkeeper; none: no opponents at all
  hold_cycles: 5               # an opponent that keeps the ball 5 cycles has won it
  helios: env                  # rcssserver: env ($HELIOS) or helios-base's folder
