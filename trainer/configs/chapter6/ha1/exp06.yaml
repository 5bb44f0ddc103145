# Thesis Table 13 experiment 6, default action Hunt 1 (Goto Ball), section 6.5.1.
base: ../skills/exp06.yaml
name: ha1-exp06
player:
  default_action: hunt1
