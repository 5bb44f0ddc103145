# Thesis chapter 6 settings: the GA of Table 11 and the games of Table 12, in SimpleSoccer's
# native mode with the reduced vision of 6.3 (90 degrees, 5 cells). The skill-set experiments
# (skills/expNN.yaml) and the default-action series (ha1/, ha2/, ha3/, none/, none-hunt/)
# start from this file.
name: table11
trials: 10
seed: 1
ga:
  population: 500
  generations: 500
  max_length: 64
  premise_probability: 0.95
  selection: elitist
  elite_retention: 0.025
  crossover: one_point
  crossover_probability: 0.95
  mutation_rate: 0.10
  mutation_probability: 0.15
  target_fitness: 0            # Table 12: no target fitness
fitness:
  function: simplesoccer       # composite (Equation 7); section 6.6 also uses goals
  games: 1
player:
  mode: native                 # (action, direction, power) consequents
  actions: [Turn, Dash, Kick, DoNothing]   # the base skills of chapter 6
  visible_premise: false
  toward_directions: false
  default_action: hunt1
simulator: ../../../simplesoccer/config/chapter6.yaml
snapshots: [1, 100, 200, 300, 400, 500]    # fitness ring graphs (thesis 7.6.1)
walk:
  walks: 5
  steps: 100000
