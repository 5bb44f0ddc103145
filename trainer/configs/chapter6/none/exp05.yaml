# Thesis Table 13 experiment 5, no default action, no Hunt consequent, section 6.5.4.1.
base: ../skills/exp05.yaml
name: none-exp05
player:
  default_action: none
