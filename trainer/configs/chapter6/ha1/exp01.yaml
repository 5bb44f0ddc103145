# Thesis Table 13 experiment 1, default action Hunt 1 (Goto Ball), section 6.5.1.
base: ../skills/exp01.yaml
name: ha1-exp01
player:
  default_action: hunt1
