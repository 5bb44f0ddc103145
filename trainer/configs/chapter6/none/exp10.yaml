# Thesis Table 13 experiment 10, no default action, no Hunt consequent, section 6.5.4.1.
base: ../skills/exp10.yaml
name: none-exp10
player:
  default_action: none
