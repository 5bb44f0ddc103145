# Thesis Table 13 experiment 8, no default action; the Visible premise and the Hunt consequent allowed, section 6.5.4.2.
base: ../skills/exp08.yaml
name: none-hunt-exp08
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, RunTowardGoal, Hunt]
  visible_premise: true
  toward_directions: false
  default_action: none
