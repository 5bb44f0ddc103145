# Thesis Table 13 experiment 7, default action Hunt 2 (Locate Ball), section 6.5.2.
base: ../skills/exp07.yaml
name: ha2-exp07
player:
  default_action: hunt2
