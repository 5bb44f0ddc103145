# Thesis Table 13 experiment 5, default action Hunt 2 (Locate Ball), section 6.5.2.
base: ../skills/exp05.yaml
name: ha2-exp05
player:
  default_action: hunt2
