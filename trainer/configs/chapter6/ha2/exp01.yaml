# Thesis Table 13 experiment 1, default action Hunt 2 (Locate Ball), section 6.5.2.
base: ../skills/exp01.yaml
name: ha2-exp01
player:
  default_action: hunt2
