# Thesis Table 13 experiment 13, default action Hunt 2 (Locate Ball), section 6.5.2.
base: ../skills/exp13.yaml
name: ha2-exp13
player:
  default_action: hunt2
