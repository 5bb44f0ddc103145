# Thesis Table 13 experiment 14, default action Hunt 2 (Locate Ball), section 6.5.2.
base: ../skills/exp14.yaml
name: ha2-exp14
player:
  default_action: hunt2
