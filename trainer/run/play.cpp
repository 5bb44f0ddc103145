#include "run/play.hpp"

#include <cstdio>

#include "brain/rule_text.hpp"
#include "run/experiment.hpp"

namespace run {

PlaySummary play(const PlayOptions& o, bool print) {
  const Experiment e = o.config.empty() ? default_experiment() : load_experiment(o.config);
  const brain::RuleSet rules = brain::load_rules(o.ruleset, e.skills);
  const brain::Engine engine(rules, e.setup.player.membership, e.setup.player.engine);
  skills::Player player(engine, e.setup.player.default_action, o.seed);
  simplesoccer::Game game(e.setup.simulator, 1, 0, o.seed);
  PlaySummary s;
  s.games = o.games;
  double goals = 0, kicks = 0, fitness = 0;
  for (int g = 0; g < o.games; ++g) {
    simplesoccer::Replay replay;
    const bool record = g == 0 && !o.replay.empty();
    const evaluation::GameOutcome out =
        evaluation::play_game(game, player, evaluation::game_seed(o.seed, g), record ? &replay : nullptr);
    if (record) simplesoccer::save_replay(o.replay, replay);
    goals += out.goals;
    kicks += out.kicks;
    fitness += evaluation::fitness(e.setup.fitness, out, e.setup.simulator.distance_normaliser());
    s.games_with_goal += out.goals > 0;
    if (print) std::printf("game %d: %d goals, %d kicks, %d ticks\n", g + 1, out.goals, out.kicks, out.ticks);
  }
  const double n = o.games;
  s.goals_per_game = goals / n;
  s.kicks_per_game = kicks / n;
  s.mean_fitness = fitness / n;
  if (print)
    std::printf("%d games: %.3f goals per game, %.1f%% of games with at least one goal, mean fitness %.4f\n",
                o.games, s.goals_per_game, 100.0 * s.games_with_goal / n, s.mean_fitness);
  return s;
}

}  // namespace run
