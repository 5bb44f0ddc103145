# Thesis Table 13 experiment 3, default action Hunt 2 (Locate Ball), section 6.5.2.
base: ../skills/exp03.yaml
name: ha2-exp03
player:
  default_action: hunt2
