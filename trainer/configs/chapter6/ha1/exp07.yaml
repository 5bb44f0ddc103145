# Thesis Table 13 experiment 7, default action Hunt 1 (Goto Ball), section 6.5.1.
base: ../skills/exp07.yaml
name: ha1-exp07
player:
  default_action: hunt1
