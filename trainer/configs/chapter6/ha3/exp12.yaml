# Thesis Table 13 experiment 12, default action Hunt 3 (Random Turn), section 6.5.3.
base: ../skills/exp12.yaml
name: ha3-exp12
player:
  default_action: hunt3
