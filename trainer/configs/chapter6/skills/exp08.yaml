# Thesis Table 13, experiment 8: base + RunTowardGoal.
base: ../table11.yaml
name: exp08
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, RunTowardGoal]
  visible_premise: false
  toward_directions: false
