# Thesis Table 13 experiment 13, no default action, no Hunt consequent, section 6.5.4.1.
base: ../skills/exp13.yaml
name: none-exp13
player:
  default_action: none
