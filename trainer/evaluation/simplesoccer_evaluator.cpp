#include "evaluation/simplesoccer_evaluator.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace evaluation {
namespace {

using simplesoccer::Command;

// The skills' body over one SimpleSoccer player.
class Body : public skills::Body {
 public:
  Body(simplesoccer::Game& game, int id) : game_(game), id_(id) {}
  bool directional() const override { return !game_.config().robocup_emulation; }
  void turn(double d) override { game_.command(id_, Command::turn(d)); }
  void dash(double d, double p) override { game_.command(id_, Command::dash(d, p)); }
  void kick(double d, double p) override { game_.command(id_, Command::kick(d, p)); }

 private:
  simplesoccer::Game& game_;
  int id_;
};

skills::Senses senses(const simplesoccer::View& v) {
  skills::Senses s;
  s.percept.ball_visible = v.ball.visible;
  s.percept.ball_distance = v.ball.distance;
  s.percept.ball_direction = v.ball.direction;
  const simplesoccer::Seen& goal = v.attacked_goal();
  s.percept.goal_visible = goal.visible;
  s.percept.goal_distance = goal.distance;
  s.percept.goal_direction = goal.direction;
  s.ball_kickable = v.ball_kickable;
  return s;
}

}  // namespace

std::uint64_t game_seed(std::uint64_t seed, int k) { return ga::mix_seed(seed, 0x67616d65, static_cast<std::uint64_t>(k)); }

GameOutcome play_game(simplesoccer::Game& game, skills::Player& player, std::uint64_t seed,
                      simplesoccer::Replay* replay) {
  game.reset(seed);
  player.reset(ga::mix_seed(seed, 0x706c6179));
  Body body(game, 0);
  std::optional<simplesoccer::Recorder> recorder;
  if (replay) recorder.emplace(game);
  while (!game.over()) {
    player.act(senses(game.view(0)), body);
    game.tick();
    if (recorder) recorder->capture();
  }
  if (recorder) *replay = recorder->finish();
  const simplesoccer::Stats& st = game.stats();
  const int team = simplesoccer::index(game.team(0));
  return {st.goals[static_cast<std::size_t>(team)], st.players[0].kicks, st.ticks,
          st.min_ball_goal_distance[static_cast<std::size_t>(team)]};
}

SimpleSoccerEvaluator::SimpleSoccerEvaluator(SimpleSoccerSetup setup, int threads)
    : setup_(std::move(setup)),
      threads_(threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))) {
  simplesoccer::validate(setup_.simulator, "simulator configuration");
  if (setup_.games < 1) throw std::invalid_argument("fitness: games must be at least 1");
}

ga::Evaluation SimpleSoccerEvaluator::evaluate_one(const ga::Chromosome& chromosome, std::uint64_t seed,
                                                   simplesoccer::Game& game) const {
  ga::Evaluation e;
  const brain::RuleSet rules = ga::decode(chromosome);
  if (rules.rules.empty()) return e;  // invalid: no valid rule, fitness 1 (thesis 4.5)
  e.valid = true;
  const brain::Engine engine(rules, setup_.player.membership, setup_.player.engine);
  skills::Player player(engine, setup_.player.default_action, seed);
  double f = 0;
  e.min_ball_goal_distance = 0;
  for (int k = 0; k < setup_.games; ++k) {
    const GameOutcome g = play_game(game, player, game_seed(seed, k));
    f += fitness(setup_.fitness, g, setup_.simulator.distance_normaliser());
    e.goals += g.goals;
    e.kicks += g.kicks;
    e.ticks += g.ticks;
    e.min_ball_goal_distance += g.min_ball_goal_distance;
  }
  const double n = setup_.games;
  e.fitness = f / n;
  e.goals /= n;
  e.kicks /= n;
  e.ticks /= n;
  e.min_ball_goal_distance /= n;
  return e;
}

void SimpleSoccerEvaluator::evaluate(std::span<const ga::Candidate> batch, std::span<ga::Evaluation> out) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    try {
      simplesoccer::Game game(setup_.simulator, 1, 0, 0);
      for (std::size_t i; (i = next++) < batch.size();)
        out[i] = evaluate_one(*batch[i].chromosome, batch[i].seed, game);
    } catch (...) {
      const std::lock_guard lock(error_mutex);
      if (!error) error = std::current_exception();
      next = batch.size();
    }
  };
  const int n = std::min<int>(threads_, static_cast<int>(batch.size()));
  {
    std::vector<std::jthread> pool;
    for (int t = 1; t < n; ++t) pool.emplace_back(work);
    work();
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace evaluation
