# Thesis Table 13 experiment 11, default action Hunt 2 (Locate Ball), section 6.5.2.
base: ../skills/exp11.yaml
name: ha2-exp11
player:
  default_action: hunt2
