# Thesis Table 13 experiment 8, default action Hunt 1 (Goto Ball), section 6.5.1.
base: ../skills/exp08.yaml
name: ha1-exp08
player:
  default_action: hunt1
