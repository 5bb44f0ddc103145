# Thesis Table 13 experiment 13, default action Hunt 3 (Random Turn), section 6.5.3.
base: ../skills/exp13.yaml
name: ha3-exp13
player:
  default_action: hunt3
