# Thesis Table 13, experiment 3: base + RunTowardGoal, RunTowardBall, GoToBall.
base: ../table11.yaml
name: exp03
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, RunTowardGoal, RunTowardBall, GoToBall]
  visible_premise: false
  toward_directions: false
