# Thesis Table 13 experiment 9, default action Hunt 3 (Random Turn), section 6.5.3.
base: ../skills/exp09.yaml
name: ha3-exp09
player:
  default_action: hunt3
