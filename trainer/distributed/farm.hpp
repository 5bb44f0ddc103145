// Evaluation farmed out over the ranks of a job (job.hpp). Rank 0 keeps the GA, the walk or the
// series; it hands out chunks of each batch to the workers and to its own threads as each
// becomes free, chunks shrinking as the batch runs out (guided self-scheduling), so a slow node
// never holds the rest back. A record depends on its candidate and seed only, so a run is the
// same whatever the ranks, threads and chunks: farming changes where, never what.
#pragma once

#include <chrono>
#include <memory>
#include <vector>

#include "distributed/job.hpp"
#include "experiment/experiment.hpp"
#include "ga/evaluation.hpp"
#include "robocup/evaluator.hpp"

namespace distributed {

// An evaluator of the experiment on this process's cores: threads over SimpleSoccer, or
// rcssserver pitches of its own. `threads` 0: one per core (or the experiment's servers).
// In a job of many ranks, RoboCup servers go into the rank's private network (`isolation`).
struct LocalEvaluator {
  std::unique_ptr<ga::Evaluator> evaluator;
  int threads = 1;
  std::string isolation;  // where its servers listen (empty in SimpleSoccer)
};
LocalEvaluator local_evaluator(const experiment::Experiment& e, int threads, rcss::Isolation isolation);

// The evaluator of a command: local in a job of one, farmed out over the ranks otherwise.
std::unique_ptr<ga::Evaluator> evaluator(const experiment::Experiment& e, int threads,
                                         rcss::Isolation isolation);

// The RoboCup episodes an evaluator kept of its last batch, or nullptr if it keeps none.
const std::vector<std::vector<robocup::EpisodeLog>>* episodes(const ga::Evaluator& evaluator);

// Keeps the RoboCup servers of a command off the host's network, before any thread starts;
// says how (for rcssserver.txt). Alone, the process moves into a network namespace of its own
// (robocup::isolate_servers). A rank of a job of many needs the host's network for MPI, so it
// stays, and starts its servers and their clients in a private namespace of the rank
// (rcss::PrivateNetwork). `required` that cannot be met throws; `preferred` warns.
std::string isolate_servers(rcss::Isolation requested);

class FarmEvaluator : public ga::Evaluator, public robocup::EpisodeSource {
 public:
  // Sends the experiment to every worker and waits until each has built its evaluator.
  FarmEvaluator(Job& job, const experiment::Experiment& e, int threads, rcss::Isolation isolation);
  void evaluate(std::span<const ga::Candidate> batch, std::span<ga::Evaluation> out) override;
  std::string report() const override;
  const std::vector<std::vector<robocup::EpisodeLog>>* episodes() const override {
    return robocup_ ? &episodes_ : nullptr;
  }

 private:
  struct Worker {
    int threads = 1;
    int outstanding = 0;
    long long evaluated = 0;  // in the last batch
  };
  void handle(const Message& m, std::span<ga::Evaluation> out, std::size_t& done);
  [[noreturn]] void fail(int rank, const std::string& what) const;

  Job& job_;
  bool robocup_;
  std::uint64_t setup_;
  LocalEvaluator local_;
  std::vector<Worker> workers_;  // by rank; [0] is this rank's own threads
  std::vector<std::vector<robocup::EpisodeLog>> episodes_;
  double seconds_ = 0, messaging_seconds_ = 0;
  std::size_t bytes_ = 0;
};

// A worker rank: builds the evaluators rank 0 sends and evaluates its chunks until rank 0
// stops the job. Returns the process exit status.
int serve(Job& job);

}  // namespace distributed
