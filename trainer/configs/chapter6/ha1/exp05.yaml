# Thesis Table 13 experiment 5, default action Hunt 1 (Goto Ball), section 6.5.1.
base: ../skills/exp05.yaml
name: ha1-exp05
player:
  default_action: hunt1
