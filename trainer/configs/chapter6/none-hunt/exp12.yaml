# Thesis Table 13 experiment 12, no default action; the Visible premise and the Hunt consequent allowed, section 6.5.4.2.
base: ../skills/exp12.yaml
name: none-hunt-exp12
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, DribbleTowardGoal, Hunt]
  visible_premise: true
  toward_directions: false
  default_action: none
