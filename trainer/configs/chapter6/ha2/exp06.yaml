# Thesis Table 13 experiment 6, default action Hunt 2 (Locate Ball), section 6.5.2.
base: ../skills/exp06.yaml
name: ha2-exp06
player:
  default_action: hunt2
