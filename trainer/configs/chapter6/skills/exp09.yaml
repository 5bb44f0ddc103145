# Thesis Table 13, experiment 9: base + RunTowardBall.
base: ../table11.yaml
name: exp09
player:
  mode: native
  actions: [Turn, Dash, Kick, DoNothing, RunTowardBall]
  visible_premise: false
  toward_directions: false
