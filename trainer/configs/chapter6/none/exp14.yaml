# Thesis Table 13 experiment 14, no default action, no Hunt consequent, section 6.5.4.1.
base: ../skills/exp14.yaml
name: none-exp14
player:
  default_action: none
