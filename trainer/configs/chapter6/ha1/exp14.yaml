# Thesis Table 13 experiment 14, default action Hunt 1 (Goto Ball), section 6.5.1.
base: ../skills/exp14.yaml
name: ha1-exp14
player:
  default_action: hunt1
