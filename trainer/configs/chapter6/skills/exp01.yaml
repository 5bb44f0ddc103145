# Thesis Table 13, experiment 1: base skills.
base: ../table11.yaml
name: exp01
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing]
  visible_premise: false
  toward_directions: false
