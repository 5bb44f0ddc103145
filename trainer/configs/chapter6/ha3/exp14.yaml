# Thesis Table 13 experiment 14, default action Hunt 3 (Random Turn), section 6.5.3.
base: ../skills/exp14.yaml
name: ha3-exp14
player:
  default_action: hunt3
