# Thesis Table 13, experiment 12: base + DribbleTowardGoal.
base: ../table11.yaml
name: exp12
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, DribbleTowardGoal]
  visible_premise: false
  toward_directions: false
