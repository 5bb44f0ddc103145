# Thesis Table 13 experiment 9, default action Hunt 1 (Goto Ball), section 6.5.1.
base: ../skills/exp09.yaml
name: ha1-exp09
player:
  default_action: hunt1
