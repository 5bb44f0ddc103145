#include "robocup/evaluator.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>

#include "ga/chromosome.hpp"
#include "parallel/parallel_for.hpp"

namespace robocup {
namespace {

// What the fitness functions need of an episode.
evaluation::GameOutcome outcome(const EpisodeResult& r) {
  return {r.goals,
          r.kicks,
          r.cycles,
          r.closest_to_goal,
          r.start_to_goal,
          r.shots,
          r.end == EpisodeEnd::Caught || r.end == EpisodeEnd::Lost};
}

}  // namespace

std::string isolate_servers(rcss::Isolation mode) {
  // Once per process (a process cannot leave its namespace); later calls only check their mode.
  static const rcss::IsolationResult result = [mode] {
    rcss::IsolationResult r = rcss::isolate_network(mode);
    if (!r.isolated && mode == rcss::Isolation::Preferred)
      spdlog::warn(
          "cannot isolate the training servers ({}); they listen on every network interface of this machine",
          r.detail);
    return r;
  }();
  if (mode == rcss::Isolation::Required && !result.isolated)
    throw std::runtime_error("network isolation of the training servers is required but unavailable: " +
                             result.detail);
  return result.isolated ? result.detail : "none (" + result.detail + ")";
}

RoboCupEvaluator::RoboCupEvaluator(RoboCupSetup setup, const std::atomic<bool>& stop)
    : setup_(std::move(setup)), stop_(stop) {
  if (setup_.games < 1) throw std::invalid_argument("fitness: games must be at least 1");
  if (setup_.fitness == evaluation::FitnessFunction::SimpleSoccer)
    throw std::invalid_argument(
        "fitness: the simplesoccer function (Eq 7) needs SimpleSoccer; use robocup (Eq 6) or goals");
  setup_.pitch.player.default_action = setup_.player.default_action;
  pitches_.resize(static_cast<std::size_t>(parallel::worker_count(setup_.servers)));
}

RoboCupEvaluator::~RoboCupEvaluator() = default;

Pitch& RoboCupEvaluator::pitch(int k) {
  auto& slot = pitches_[static_cast<std::size_t>(k)];
  if (!slot) {
    auto p = std::make_unique<Pitch>(setup_.pitch, stop_);
    const std::lock_guard lock(mutex_);
    slot = std::move(p);
  }
  return *slot;
}

long long RoboCupEvaluator::cycles() const {
  const std::lock_guard lock(mutex_);
  long long n = 0;
  for (const auto& p : pitches_)
    if (p) n += p->cycles();
  return n;
}

std::vector<pid_t> RoboCupEvaluator::server_pids() const {
  const std::lock_guard lock(mutex_);
  std::vector<pid_t> pids;
  for (const auto& p : pitches_)
    if (p) pids.push_back(p->server_pid());
  return pids;
}

std::vector<pid_t> RoboCupEvaluator::opponent_pids() const {
  const std::lock_guard lock(mutex_);
  std::vector<pid_t> pids;
  for (const auto& p : pitches_)
    if (p)
      for (const pid_t o : p->opponent_pids()) pids.push_back(o);
  return pids;
}

EpisodeLog RoboCupEvaluator::play_episode(const brain::Engine& engine, std::uint64_t seed, int k,
                                          const CycleObserver& observer) {
  for (int attempt = 1;; ++attempt) {
    try {
      const EpisodeResult r = pitch(k).play(engine, seed, observer);
      return {seed, r, evaluation::fitness(setup_.fitness, outcome(r), 1)};
    } catch (const PitchFailure& failure) {
      {
        const std::lock_guard lock(mutex_);
        pitches_[static_cast<std::size_t>(k)].reset();  // stops that server
      }
      ++restarts_;
      if (attempt >= setup_.attempts)
        throw std::runtime_error("a pitch (rcssserver and its clients) failed " + std::to_string(attempt) +
                                 " times in a row on one episode; last: " + failure.what());
      spdlog::warn("{}\nrestarting that pitch and playing the episode again", failure.what());
    }
  }
}

ga::Evaluation RoboCupEvaluator::evaluate_rules(const brain::RuleSet& rules, std::uint64_t seed, int k,
                                                std::vector<EpisodeLog>* episodes,
                                                const CycleObserver& observer) {
  if (rules.rules.empty()) return {};  // invalid: no valid rule, fitness 1 (thesis 4.5)
  const brain::Engine engine(rules, setup_.player.membership, setup_.player.engine);
  evaluation::GameMean mean;
  for (int g = 0; g < setup_.games; ++g) {
    const EpisodeLog l = play_episode(engine, evaluation::game_seed(seed, g), k, observer);
    mean.add(l.fitness, outcome(l.result));
    if (episodes) episodes->push_back(l);
  }
  return mean.mean();
}

void RoboCupEvaluator::evaluate(std::span<const ga::Candidate> batch, std::span<ga::Evaluation> out) {
  last_batch_.assign(batch.size(), {});
  parallel::parallel_for(batch.size(), servers(), [&](int k, std::size_t i) {
    out[i] = evaluate_rules(ga::decode(*batch[i].chromosome), batch[i].seed, k, &last_batch_[i]);
  });
}

}  // namespace robocup
