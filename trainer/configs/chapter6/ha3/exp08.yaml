# Thesis Table 13 experiment 8, default action Hunt 3 (Random Turn), section 6.5.3.
base: ../skills/exp08.yaml
name: ha3-exp08
player:
  default_action: hunt3
