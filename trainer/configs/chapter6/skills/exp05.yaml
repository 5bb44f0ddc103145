# Thesis Table 13, experiment 5: base + RunTowardGoal, RunTowardBall, GoToBall, KickTowardGoal, DribbleTowardGoal.
base: ../table11.yaml
name: exp05
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, RunTowardGoal, RunTowardBall, GoToBall, KickTowardGoal, DribbleTowardGoal]
  visible_premise: false
  toward_directions: false
