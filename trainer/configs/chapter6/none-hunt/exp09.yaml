# Thesis Table 13 experiment 9, no default action; the Visible premise and the Hunt consequent allowed, section 6.5.4.2.
base: ../skills/exp09.yaml
name: none-hunt-exp09
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, RunTowardBall, Hunt]
  visible_premise: true
  toward_directions: false
  default_action: none
