# Thesis Table 13 experiment 2, default action Hunt 1 (Goto Ball), section 6.5.1.
base: ../skills/exp02.yaml
name: ha1-exp02
player:
  default_action: hunt1
