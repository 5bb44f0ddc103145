# Thesis Table 13, experiment 7: base + RunTowardGoal, RunTowardBall, GoToBall, KickTowardGoal, DribbleTowardGoal, Dribble + added directions.
base: ../table11.yaml
name: exp07
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, RunTowardGoal, RunTowardBall, GoToBall, KickTowardGoal, DribbleTowardGoal, Dribble]
  visible_premise: false
  toward_directions: true
