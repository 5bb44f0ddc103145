# Thesis Table 13 experiment 6, no default action, no Hunt consequent, section 6.5.4.1.
base: ../skills/exp06.yaml
name: none-exp06
player:
  default_action: none
