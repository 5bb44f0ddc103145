# Thesis Table 13 experiment 4, default action Hunt 1 (Goto Ball), section 6.5.1.
base: ../skills/exp04.yaml
name: ha1-exp04
player:
  default_action: hunt1
