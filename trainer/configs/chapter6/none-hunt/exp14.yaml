# Thesis Table 13 experiment 14, no default action; the Visible premise and the Hunt consequent allowed, section 6.5.4.2.
base: ../skills/exp14.yaml
name: none-hunt-exp14
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, Hunt]
  visible_premise: true
  toward_directions: true
  default_action: none
