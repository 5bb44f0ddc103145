// Evaluation on rcssserver (thesis chapter 5): a pool of pitches, one thread each (default one
// per core), takes the candidates of a batch in turn. A pitch whose server dies or stops
// answering is replaced by a new server and the candidate played again, so nothing is lost.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <vector>

#include "evaluation/fitness.hpp"
#include "evaluation/player.hpp"
#include "ga/evaluation.hpp"
#include "rcss/isolation.hpp"
#include "robocup/pitch.hpp"

namespace robocup {

struct RoboCupSetup {
  evaluation::PlayerSetup player;  // membership (metres), engine options, default action
  evaluation::FitnessFunction fitness = evaluation::FitnessFunction::RoboCup;  // Eq 6
  int games = 1;  // episodes per evaluation; fitness is their mean
  PitchSettings pitch;
  int servers = 0;   // 0: one per core
  int attempts = 3;  // pitches a candidate may wear out before the run stops
};

// One evaluation's episodes, for the run folder.
struct EpisodeLog {
  std::uint64_t seed = 0;
  EpisodeResult result;
  double fitness = 1;
};

// Moves this process into a network namespace of its own (rcss/isolation.hpp) so that the
// servers it starts are reachable only from here; once per process, before any thread starts.
// When the kernel refuses and `mode` allows it, warns once on stderr. Returns what was done.
std::string isolate_servers(rcss::Isolation mode);

// An evaluator that may keep each candidate's RoboCup episodes of its last batch (run folders
// write them to episodes.csv).
class EpisodeSource {
 public:
  virtual ~EpisodeSource() = default;
  // By candidate; nullptr when this evaluator plays no RoboCup episodes.
  virtual const std::vector<std::vector<EpisodeLog>>* episodes() const = 0;
};

class RoboCupEvaluator : public ga::Evaluator, public EpisodeSource {
 public:
  RoboCupEvaluator(RoboCupSetup setup, const std::atomic<bool>& stop);
  ~RoboCupEvaluator() override;
  void evaluate(std::span<const ga::Candidate> batch, std::span<ga::Evaluation> out) override;
  // One episode on pitch `k` (started if need be), replacing a failed pitch and playing again.
  EpisodeLog play_episode(const brain::Engine& engine, std::uint64_t seed, int k,
                          const CycleObserver& observer = {});
  // One rule set, `games` episodes, on pitch `k` (started if need be).
  ga::Evaluation evaluate_rules(const brain::RuleSet& rules, std::uint64_t seed, int k,
                                std::vector<EpisodeLog>* episodes = nullptr,
                                const CycleObserver& observer = {});

  int servers() const { return static_cast<int>(pitches_.size()); }
  int restarts() const { return restarts_; }
  long long cycles() const;
  std::vector<pid_t> server_pids() const;    // of the pitches running now (tests kill them)
  std::vector<pid_t> opponent_pids() const;  // of their opponents
  // The episodes of the last batch, by candidate.
  const std::vector<std::vector<EpisodeLog>>& last_batch() const { return last_batch_; }
  const std::vector<std::vector<EpisodeLog>>* episodes() const override { return &last_batch_; }
  const RoboCupSetup& setup() const { return setup_; }

 private:
  Pitch& pitch(int k);

  RoboCupSetup setup_;
  const std::atomic<bool>& stop_;
  std::vector<std::unique_ptr<Pitch>> pitches_;
  mutable std::mutex mutex_;  // guards pitches_ slots for server_pids()
  std::atomic<int> restarts_{0};
  std::vector<std::vector<EpisodeLog>> last_batch_;
};

}  // namespace robocup
