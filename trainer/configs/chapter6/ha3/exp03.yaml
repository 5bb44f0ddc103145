# Thesis Table 13 experiment 3, default action Hunt 3 (Random Turn), section 6.5.3.
base: ../skills/exp03.yaml
name: ha3-exp03
player:
  default_action: hunt3
