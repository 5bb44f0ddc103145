# Thesis Table 13 experiment 13, no default action; the Visible premise and the Hunt consequent allowed, section 6.5.4.2.
base: ../skills/exp13.yaml
name: none-hunt-exp13
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, Dribble, Hunt]
  visible_premise: true
  toward_directions: false
  default_action: none
