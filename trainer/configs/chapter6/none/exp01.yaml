# Thesis Table 13 experiment 1, no default action, no Hunt consequent, section 6.5.4.1.
base: ../skills/exp01.yaml
name: none-exp01
player:
  default_action: none
