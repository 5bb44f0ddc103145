# Thesis Table 13 experiment 3, no default action; the Visible premise and the Hunt consequent allowed, section 6.5.4.2.
base: ../skills/exp03.yaml
name: none-hunt-exp03
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, RunTowardGoal, RunTowardBall, GoToBall, Hunt]
  visible_premise: true
  toward_directions: false
  default_action: none
