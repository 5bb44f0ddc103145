# Thesis Table 13 experiment 12, no default action, no Hunt consequent, section 6.5.4.1.
base: ../skills/exp12.yaml
name: none-exp12
player:
  default_action: none
