# Thesis Table 13 experiment 11, default action Hunt 1 (Goto Ball), section 6.5.1.
base: ../skills/exp11.yaml
name: ha1-exp11
player:
  default_action: hunt1
