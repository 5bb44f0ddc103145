# Thesis Table 13, experiment 14: base skills + added directions.
base: ../table11.yaml
name: exp14
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing]
  visible_premise: false
  toward_directions: true
