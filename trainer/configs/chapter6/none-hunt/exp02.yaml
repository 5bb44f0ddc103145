# Thesis Table 13 experiment 2, no default action; the Visible premise and the Hunt consequent allowed, section 6.5.4.2.
base: ../skills/exp02.yaml
name: none-hunt-exp02
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, RunTowardGoal, RunTowardBall, Hunt]
  visible_premise: true
  toward_directions: false
  default_action: none
