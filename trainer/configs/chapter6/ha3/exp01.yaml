# Thesis Table 13 experiment 1, default action Hunt 3 (Random Turn), section 6.5.3.
base: ../skills/exp01.yaml
name: ha3-exp01
player:
  default_action: hunt3
