# Thesis Table 13 experiment 8, default action Hunt 2 (Locate Ball), section 6.5.2.
base: ../skills/exp08.yaml
name: ha2-exp08
player:
  default_action: hunt2
