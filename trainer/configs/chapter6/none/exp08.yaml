# Thesis Table 13 experiment 8, no default action, no Hunt consequent, section 6.5.4.1.
base: ../skills/exp08.yaml
name: none-exp08
player:
  default_action: none
