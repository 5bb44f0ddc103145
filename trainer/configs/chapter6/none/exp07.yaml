# Thesis Table 13 experiment 7, no default action, no Hunt consequent, section 6.5.4.1.
base: ../skills/exp07.yaml
name: none-exp07
player:
  default_action: none
