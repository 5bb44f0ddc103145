# Thesis Table 13, experiment 13: base + Dribble.
base: ../table11.yaml
name: exp13
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, Dribble]
  visible_premise: false
  toward_directions: false
