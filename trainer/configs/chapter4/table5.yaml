# Thesis Table 5: the initial SimpleSoccer trials of chapter 4 (section 4.6.3), the default
# main job. 20 trials of 25 generations of 200 rule sets, one game per evaluation, scored by
# the SimpleSoccer composite fitness (Equation 7).
name: table5
trials: 20
seed: 1
ga:
  population: 200
  generations: 25
  max_length: 64               # genes
  premise_probability: 0.95    # initialisation (thesis 7.3)
  selection: roulette          # roulette | tournament | elitist
  tournament_size: 2           # tournament only
  tournament_selector: 0.75    # tournament only: chance that the fitter entrant wins
  elite_retention: 0.05        # elitist only: share copied unchanged
  crossover: one_point         # one_point | two_point (cut and splice)
  crossover_probability: 0.8
  mutation_rate: 0.10          # share of a mutated chromosome's genes that change
  mutation_probability: 0.35   # chance that a child undergoes mutation
  target_fitness: 0.05         # stop a trial when the best is at or below this (10 goals); 0: never
  random_search: false         # true: every generation a fresh random population (thesis 4.7.5)
fitness:
  function: simplesoccer       # goals (Eq 5) | robocup (Eq 6) | simplesoccer (Eq 7)
  games: 1                     # games per evaluation; fitness is their mean
player:
  mode: emulation              # RoboCup emulation: Dash and Kick take only a power (Table 2)
  actions: [Turn, Dash, Kick, RunTowardGoal, RunTowardBall, GoToBall, KickTowardGoal,
            DribbleTowardGoal, Dribble, DoNothing]
  visible_premise: false
  toward_directions: false
  default_action: hunt1        # none | hunt1 (Goto Ball) | hunt2 (Locate Ball) | hunt3 (Random Turn)
  membership: default          # default (rulesets/membership/simplesoccer.yaml) or a file
  unseen: complement           # an unseen object is in no set: IS gives 0, IS NOT 1; zero: both 0
  ties: first_rule             # equal support: the earlier rule's action (first_rule) or the later
  directional: false           # rcssserver: true dashes and kicks in the skill's direction (not thesis)
simulator: default             # default (simplesoccer/config/default.yaml) or a file
