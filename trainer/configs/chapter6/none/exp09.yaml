# Thesis Table 13 experiment 9, no default action, no Hunt consequent, section 6.5.4.1.
base: ../skills/exp09.yaml
name: none-exp09
player:
  default_action: none
