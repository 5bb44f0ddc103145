# Thesis Table 13, experiment 11: base + KickTowardGoal.
base: ../table11.yaml
name: exp11
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, KickTowardGoal]
  visible_premise: false
  toward_directions: false
