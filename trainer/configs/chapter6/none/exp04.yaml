# Thesis Table 13 experiment 4, no default action, no Hunt consequent, section 6.5.4.1.
base: ../skills/exp04.yaml
name: none-exp04
player:
  default_action: none
