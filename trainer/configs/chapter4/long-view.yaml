# Table 5 with a 40-cell view length (simplesoccer/config/long-view.yaml), under which the
# thesis's printed SimpleSoccer rule set (rulesets/thesis-simplesoccer.rules) scores:
#   trainer play --ruleset rulesets/thesis-simplesoccer.rules --config trainer/configs/chapter4/long-view.yaml
base: table5.yaml
name: long-view
simulator: ../../../simplesoccer/config/long-view.yaml
