# Thesis Table 13 experiment 13, default action Hunt 1 (Goto Ball), section 6.5.1.
base: ../skills/exp13.yaml
name: ha1-exp13
player:
  default_action: hunt1
