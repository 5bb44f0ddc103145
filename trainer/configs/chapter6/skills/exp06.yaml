# Thesis Table 13, experiment 6: base + RunTowardGoal, RunTowardBall, GoToBall, KickTowardGoal, DribbleTowardGoal, Dribble.
base: ../table11.yaml
name: exp06
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, RunTowardGoal, RunTowardBall, GoToBall, KickTowardGoal, DribbleTowardGoal, Dribble]
  visible_premise: false
  toward_directions: false
