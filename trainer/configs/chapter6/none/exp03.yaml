# Thesis Table 13 experiment 3, no default action, no Hunt consequent, section 6.5.4.1.
base: ../skills/exp03.yaml
name: none-exp03
player:
  default_action: none
