# Thesis Table 13 experiment 9, default action Hunt 2 (Locate Ball), section 6.5.2.
base: ../skills/exp09.yaml
name: ha2-exp09
player:
  default_action: hunt2
