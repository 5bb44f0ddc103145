# Thesis Table 13 experiment 12, default action Hunt 1 (Goto Ball), section 6.5.1.
base: ../skills/exp12.yaml
name: ha1-exp12
player:
  default_action: hunt1
