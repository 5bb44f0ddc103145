# Thesis Table 13 experiment 5, default action Hunt 3 (Random Turn), section 6.5.3.
base: ../skills/exp05.yaml
name: ha3-exp05
player:
  default_action: hunt3
