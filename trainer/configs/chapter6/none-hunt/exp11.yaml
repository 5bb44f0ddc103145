# Thesis Table 13 experiment 11, no default action; the Visible premise and the Hunt consequent allowed, section 6.5.4.2.
base: ../skills/exp11.yaml
name: none-hunt-exp11
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, KickTowardGoal, Hunt]
  visible_premise: true
  toward_directions: false
  default_action: none
