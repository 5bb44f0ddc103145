# Thesis Table 13 experiment 4, default action Hunt 2 (Locate Ball), section 6.5.2.
base: ../skills/exp04.yaml
name: ha2-exp04
player:
  default_action: hunt2
