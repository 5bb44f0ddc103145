# Thesis Table 13 experiment 10, default action Hunt 3 (Random Turn), section 6.5.3.
base: ../skills/exp10.yaml
name: ha3-exp10
player:
  default_action: hunt3
