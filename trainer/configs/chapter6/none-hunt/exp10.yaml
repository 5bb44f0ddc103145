# Thesis Table 13 experiment 10, no default action; the Visible premise and the Hunt consequent allowed, section 6.5.4.2.
base: ../skills/exp10.yaml
name: none-hunt-exp10
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, GoToBall, Hunt]
  visible_premise: true
  toward_directions: false
  default_action: none
