# Thesis Table 13 experiment 2, default action Hunt 3 (Random Turn), section 6.5.3.
base: ../skills/exp02.yaml
name: ha3-exp02
player:
  default_action: hunt3
