# Thesis Table 13, experiment 2: base + RunTowardGoal, RunTowardBall.
base: ../table11.yaml
name: exp02
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, RunTowardGoal, RunTowardBall]
  visible_premise: false
  toward_directions: false
