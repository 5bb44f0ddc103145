# Thesis Table 13, experiment 10: base + GoToBall.
base: ../table11.yaml
name: exp10
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, GoToBall]
  visible_premise: false
  toward_directions: false
