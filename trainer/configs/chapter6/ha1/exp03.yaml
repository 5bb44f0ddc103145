# Thesis Table 13 experiment 3, default action Hunt 1 (Goto Ball), section 6.5.1.
base: ../skills/exp03.yaml
name: ha1-exp03
player:
  default_action: hunt1
