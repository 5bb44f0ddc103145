# Thesis Table 13 experiment 11, no default action, no Hunt consequent, section 6.5.4.1.
base: ../skills/exp11.yaml
name: none-exp11
player:
  default_action: none
