# Thesis Table 13 experiment 6, default action Hunt 3 (Random Turn), section 6.5.3.
base: ../skills/exp06.yaml
name: ha3-exp06
player:
  default_action: hunt3
