# Thesis Table 13 experiment 10, default action Hunt 1 (Goto Ball), section 6.5.1.
base: ../skills/exp10.yaml
name: ha1-exp10
player:
  default_action: hunt1
