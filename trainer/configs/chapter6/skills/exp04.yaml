# Thesis Table 13, experiment 4: base + RunTowardGoal, RunTowardBall, GoToBall, KickTowardGoal.
base: ../table11.yaml
name: exp04
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, RunTowardGoal, RunTowardBall, GoToBall, KickTowardGoal]
  visible_premise: false
  toward_directions: false
