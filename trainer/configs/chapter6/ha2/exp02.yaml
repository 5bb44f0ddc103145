# Thesis Table 13 experiment 2, default action Hunt 2 (Locate Ball), section 6.5.2.
base: ../skills/exp02.yaml
name: ha2-exp02
player:
  default_action: hunt2
