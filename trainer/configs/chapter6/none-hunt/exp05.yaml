# Thesis Table 13 experiment 5, no default action; the Visible premise and the Hunt consequent allowed, section 6.5.4.2.
base: ../skills/exp05.yaml
name: none-hunt-exp05
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, RunTowardGoal, RunTowardBall, GoToBall, KickTowardGoal, DribbleTowardGoal, Hunt]
  visible_premise: true
  toward_directions: false
  default_action: none
