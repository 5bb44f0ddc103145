# Thesis Table 13 experiment 2, no default action, no Hunt consequent, section 6.5.4.1.
base: ../skills/exp02.yaml
name: none-exp02
player:
  default_action: none
