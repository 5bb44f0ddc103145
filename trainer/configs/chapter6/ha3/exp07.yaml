# Thesis Table 13 experiment 7, default action Hunt 3 (Random Turn), section 6.5.3.
base: ../skills/exp07.yaml
name: ha3-exp07
player:
  default_action: hunt3
