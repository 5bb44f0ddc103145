#include "robocup/evaluator.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <exception>
#include <thread>

#include "ga/chromosome.hpp"

namespace robocup {

RoboCupEvaluator::RoboCupEvaluator(RoboCupSetup setup, const std::atomic<bool>& stop)
    : setup_(std::move(setup)), stop_(stop) {
  if (setup_.games < 1) throw std::invalid_argument("fitness: games must be at least 1");
  if (setup_.fitness == evaluation::FitnessFunction::SimpleSoccer)
    throw std::invalid_argument("fitness: the simplesoccer function (Eq 7) needs SimpleSoccer; use robocup (Eq 6) or goals");
  setup_.pitch.player.default_action = setup_.player.default_action;
  const int n = setup_.servers > 0 ? setup_.servers : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  pitches_.resize(static_cast<std::size_t>(n));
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

EpisodeLog RoboCupEvaluator::play_episode(const brain::Engine& engine, std::uint64_t seed, int k,
                                          const CycleObserver& observer) {
  for (int attempt = 1;; ++attempt) {
    try {
      const EpisodeResult r = pitch(k).play(engine, seed, observer);
      return {seed, r, evaluation::fitness(setup_.fitness, {r.goals, r.kicks, r.cycles, 0}, 1)};
    } catch (const PitchFailure& failure) {
      {
        const std::lock_guard lock(mutex_);
        pitches_[static_cast<std::size_t>(k)].reset();  // stops that server
      }
      ++restarts_;
      if (attempt >= setup_.attempts)
        throw std::runtime_error("rcssserver failed " + std::to_string(attempt) + " times in a row on one episode; last: " +
                                 failure.what());
      spdlog::warn("{}\nrestarting that server and playing the episode again", failure.what());
    }
  }
}

ga::Evaluation RoboCupEvaluator::evaluate_rules(const brain::RuleSet& rules, std::uint64_t seed, int k,
                                                std::vector<EpisodeLog>* episodes, const CycleObserver& observer) {
  ga::Evaluation e;
  if (rules.rules.empty()) return e;  // invalid: no valid rule, fitness 1 (thesis 4.5)
  e.valid = true;
  const brain::Engine engine(rules, setup_.player.membership, setup_.player.engine);
  double f = 0;
  for (int g = 0; g < setup_.games; ++g) {
    const EpisodeLog l = play_episode(engine, evaluation::game_seed(seed, g), k, observer);
    f += l.fitness;
    e.goals += l.result.goals;
    e.kicks += l.result.kicks;
    e.ticks += l.result.cycles;
    if (episodes) episodes->push_back(l);
  }
  const double n = setup_.games;
  e.fitness = f / n;
  e.goals /= n;
  e.kicks /= n;
  e.ticks /= n;
  return e;
}

void RoboCupEvaluator::evaluate(std::span<const ga::Candidate> batch, std::span<ga::Evaluation> out) {
  last_batch_.assign(batch.size(), {});
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&](int k) {
    try {
      for (std::size_t i; (i = next++) < batch.size();)
        out[i] = evaluate_rules(ga::decode(*batch[i].chromosome), batch[i].seed, k, &last_batch_[i]);
    } catch (...) {
      const std::lock_guard lock(error_mutex);
      if (!error) error = std::current_exception();
      next = batch.size();
    }
  };
  const int n = std::min<int>(servers(), static_cast<int>(batch.size()));
  {
    std::vector<std::jthread> pool;
    for (int k = 1; k < n; ++k) pool.emplace_back(work, k);
    work(0);
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace robocup
