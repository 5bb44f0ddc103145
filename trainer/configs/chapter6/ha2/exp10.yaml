# Thesis Table 13 experiment 10, default action Hunt 2 (Locate Ball), section 6.5.2.
base: ../skills/exp10.yaml
name: ha2-exp10
player:
  default_action: hunt2
