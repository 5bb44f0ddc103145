# Thesis Table 13 experiment 12, default action Hunt 2 (Locate Ball), section 6.5.2.
base: ../skills/exp12.yaml
name: ha2-exp12
player:
  default_action: hunt2
