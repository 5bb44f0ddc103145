# Thesis Table 13 experiment 11, default action Hunt 3 (Random Turn), section 6.5.3.
base: ../skills/exp11.yaml
name: ha3-exp11
player:
  default_action: hunt3
