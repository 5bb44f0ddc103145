# Thesis Table 13 experiment 1, no default action; the Visible premise and the Hunt consequent allowed, section 6.5.4.2.
base: ../skills/exp01.yaml
name: none-hunt-exp01
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, Hunt]
  visible_premise: true
  toward_directions: false
  default_action: none
