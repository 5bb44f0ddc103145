# Thesis Table 13 experiment 7, no default action; the Visible premise and the Hunt consequent allowed, section 6.5.4.2.
base: ../skills/exp07.yaml
name: none-hunt-exp07
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, RunTowardGoal, RunTowardBall, GoToBall, KickTowardGoal, DribbleTowardGoal, Dribble, Hunt]
  visible_premise: true
  toward_directions: true
  default_action: none
