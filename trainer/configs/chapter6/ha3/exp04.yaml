# Thesis Table 13 experiment 4, default action Hunt 3 (Random Turn), section 6.5.3.
base: ../skills/exp04.yaml
name: ha3-exp04
player:
  default_action: hunt3
