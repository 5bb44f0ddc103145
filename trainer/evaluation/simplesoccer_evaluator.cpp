#include "evaluation/simplesoccer_evaluator.hpp"

#include <optional>
#include <vector>

#include "evaluation/opposed_game.hpp"
#include "evaluation/simplesoccer_body.hpp"
#include "ga/random.hpp"
#include "parallel/parallel_for.hpp"

namespace evaluation {

GameOutcome play_game(simplesoccer::Game& game, skills::Player& player, std::uint64_t seed,
                      simplesoccer::Replay* replay, EarlyEnd* early) {
  game.reset(seed);
  player.reset(ga::mix_seed(seed, 0x706c6179));
  SimpleSoccerBody body(game, 0);
  std::optional<simplesoccer::Recorder> recorder;
  if (replay) recorder.emplace(game);
  if (replay) early = nullptr;  // a replay shows every tick
  if (early) early->start();
  int ticks = -1;  // the final tick count, when the game ended early
  while (!game.over()) {
    if (early && early->repeats(game, player)) {
      ticks = early->final_ticks();
      break;
    }
    player.act(senses(game, 0), body);
    game.tick();
    if (recorder) recorder->capture();
    if (early) early->after_tick(game);
  }
  if (recorder) *replay = recorder->finish();
  const simplesoccer::Stats& st = game.stats();
  const int team = simplesoccer::index(game.team(0));
  return {st.goals[static_cast<std::size_t>(team)], st.players[0].kicks, ticks >= 0 ? ticks : st.ticks,
          st.min_ball_goal_distance[static_cast<std::size_t>(team)]};
}

SimpleSoccerEvaluator::SimpleSoccerEvaluator(SimpleSoccerSetup setup, int threads)
    : setup_(std::move(setup)), threads_(parallel::worker_count(threads)) {
  simplesoccer::validate(setup_.simulator, "simulator configuration");
  if (setup_.games < 1) throw std::invalid_argument("fitness: games must be at least 1");
}

ga::Evaluation SimpleSoccerEvaluator::evaluate_one(const ga::Chromosome& chromosome, std::uint64_t seed,
                                                   Field& field) const {
  const brain::RuleSet rules = ga::decode(chromosome);
  if (rules.rules.empty()) return {};  // invalid: no valid rule, fitness 1 (thesis 4.5)
  const brain::Engine engine(rules, setup_.player.membership, setup_.player.engine);
  skills::Player player(engine, setup_.player.default_action, seed);
  if (setup_.decision_memo) player.use_memo(&field.memo);
  // The early end knows a lone player's game only.
  EarlyEnd* early = setup_.early_end && setup_.opposition.count() == 0 ? &field.early : nullptr;
  GameMean mean;
  for (int k = 0; k < setup_.games; ++k) {
    const GameOutcome g =
        setup_.opposition.count() > 0
            ? play_opposed(field.game, player, game_seed(seed, k), setup_.opposition,
                           episode_controllers(setup_.opponents, setup_.opponent_ranges, game_seed(seed, k)))
                  .game
            : play_game(field.game, player, game_seed(seed, k), nullptr, early);
    mean.add(fitness(setup_.fitness, g, setup_.simulator.distance_normaliser()), g);
  }
  return mean.mean();
}

void SimpleSoccerEvaluator::evaluate(std::span<const ga::Candidate> batch, std::span<ga::Evaluation> out) {
  fields_.resize(static_cast<std::size_t>(threads_));
  parallel::parallel_for(batch.size(), threads_, [&](int worker, std::size_t i) {
    auto& field = fields_[static_cast<std::size_t>(worker)];
    if (!field)
      field.reset(new Field{simplesoccer::Game(setup_.simulator, 1, setup_.opposition.count(), 0),
                            EarlyEnd(setup_.simulator), brain::DecisionMemo()});
    out[i] = evaluate_one(*batch[i].chromosome, batch[i].seed, *field);
  });
}

}  // namespace evaluation
