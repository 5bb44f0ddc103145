#include "distributed/farm.hpp"

#include <spdlog/spdlog.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "brain/text_io.hpp"
#include "distributed/wire.hpp"
#include "evaluation/simplesoccer_evaluator.hpp"
#include "parallel/parallel_for.hpp"
#include "rcss/interrupt.hpp"

namespace distributed {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Sleeps between polls that found nothing: short while messages flow, up to 200 µs when idle,
// so that waiting costs about 1% of a core and a message waits at most that long.
class Backoff {
 public:
  void idle() {
    ::usleep(static_cast<useconds_t>(micros_));
    micros_ = std::min(micros_ * 2, 200);
  }
  void busy() { micros_ = 10; }

 private:
  int micros_ = 10;
};

// The candidates of a batch, taken in chunks by whoever is free. A taker with t threads gets
// t shares, a share being the remaining candidates over twice the job's threads.
class Cursor {
 public:
  Cursor(std::size_t count, int total_threads) : count_(count), total_(std::max(1, total_threads)) {}
  // [first, first + size) for a taker of `threads` threads; size 0 when none is left.
  std::pair<std::size_t, std::size_t> take(int threads) {
    const std::lock_guard lock(mutex_);
    const std::size_t left = count_ - next_;
    const std::size_t share = std::max<std::size_t>(1, (left + 2 * total_ - 1) / (2 * total_));
    const std::size_t size = std::min(left, share * static_cast<std::size_t>(std::max(1, threads)));
    const std::size_t first = next_;
    next_ += size;
    return {first, size};
  }
  void close() {
    const std::lock_guard lock(mutex_);
    next_ = count_;
  }

 private:
  std::mutex mutex_;
  std::size_t count_, next_ = 0;
  std::size_t total_;
};

// This rank's private network, made once: every pitch of the rank shares it, on ports of
// their own. Null, with the reason, where the kernel refuses (no CAP_SYS_ADMIN).
struct RankNetwork {
  std::shared_ptr<const rcss::PrivateNetwork> network;
  std::string detail;
};
const RankNetwork& rank_network(rcss::Isolation mode) {
  static const RankNetwork made = [] {
    try {
      return RankNetwork{std::make_shared<const rcss::PrivateNetwork>(),
                         "a network namespace of its own for each rank's servers (loopback only); MPI's "
                         "messages on the host's network"};
    } catch (const std::exception& e) {
      return RankNetwork{nullptr, std::string("none (") + e.what() + ")"};
    }
  }();
  if (mode == rcss::Isolation::Required && !made.network)
    throw std::runtime_error("network isolation of the training servers is required but unavailable: " +
                             made.detail);
  return made;
}

}  // namespace

LocalEvaluator local_evaluator(const experiment::Experiment& e, int threads, rcss::Isolation isolation) {
  if (e.environment == brain::Environment::RoboCup) {
    robocup::RoboCupSetup setup = experiment::robocup_setup(e, threads);
    std::string where = "this process's network namespace";
    if (job_size() > 1 && isolation != rcss::Isolation::Off) {
      const RankNetwork& own = rank_network(isolation);
      setup.pitch.network = own.network;
      where = own.detail;
    }
    auto r = std::make_unique<robocup::RoboCupEvaluator>(std::move(setup), rcss::stop_requested());
    const int servers = r->servers();
    return {std::move(r), servers, where};
  }
  auto s = std::make_unique<evaluation::SimpleSoccerEvaluator>(e.setup, threads);
  const int n = s->threads();
  return {std::move(s), n, ""};
}

std::unique_ptr<ga::Evaluator> evaluator(const experiment::Experiment& e, int threads,
                                         rcss::Isolation isolation) {
  if (job_size() == 1) return local_evaluator(e, threads, isolation).evaluator;
  return std::make_unique<FarmEvaluator>(*Job::current(), e, threads, isolation);
}

const std::vector<std::vector<robocup::EpisodeLog>>* episodes(const ga::Evaluator& evaluator) {
  const auto* source = dynamic_cast<const robocup::EpisodeSource*>(&evaluator);
  return source ? source->episodes() : nullptr;
}

std::string isolate_servers(rcss::Isolation requested) {
  if (job_size() == 1) return robocup::isolate_servers(requested);
  if (requested == rcss::Isolation::Off) return robocup::isolate_servers(requested);
  const RankNetwork& own = rank_network(requested);  // rank 0's; the workers report theirs
  if (!own.network)
    spdlog::warn(
        "cannot isolate the training servers of rank 0 {}; they listen on every network interface of "
        "this machine",
        own.detail);
  return own.detail;
}

// ---- rank 0 ----

FarmEvaluator::FarmEvaluator(Job& job, const experiment::Experiment& e, int threads,
                             rcss::Isolation isolation)
    : job_(job),
      robocup_(e.environment == brain::Environment::RoboCup),
      local_(local_evaluator(e, threads, isolation)),
      workers_(static_cast<std::size_t>(job.size())) {
  static std::uint64_t setups = 0;
  setup_ = ++setups;
  workers_[0].threads = local_.threads;
  const Bytes setup = encode(setup_of(e, setup_, threads, isolation));
  for (int r = 1; r < job_.size(); ++r) post(r, Tag::Setup, setup);
  Backoff backoff;
  for (int ready = 1; ready < job_.size();) {
    if (rcss::stop_requested()) throw robocup::Interrupted("interrupted while the MPI workers set up");
    Message m;
    if (!receive(-1, m)) {
      sends_done();
      backoff.idle();
      continue;
    }
    if (m.tag == Tag::Failure) fail(m.source, decode_text(m.bytes));
    if (m.tag != Tag::Ready) fail(m.source, "sent a message out of turn while setting up");
    const Ready r = decode_ready(m.bytes);
    workers_[static_cast<std::size_t>(m.source)].threads = r.threads;
    if (r.isolation.rfind("none", 0) == 0)
      spdlog::warn(
          "cannot isolate the training servers of {} {}; they listen on every network interface of its "
          "host",
          job_.describe(m.source), r.isolation);
    ++ready;
  }
  while (!sends_done()) ::usleep(10);
}

void FarmEvaluator::fail(int rank, const std::string& what) const {
  throw std::runtime_error(job_.describe(rank) + ": " + what);
}

void FarmEvaluator::handle(const Message& m, std::span<ga::Evaluation> out, std::size_t& done) {
  if (m.tag == Tag::Failure) fail(m.source, decode_text(m.bytes));
  if (m.tag != Tag::Records) fail(m.source, "sent a message out of turn");
  const Records r = decode_records(m.bytes);
  bytes_ += m.bytes.size();
  if (r.first + r.evaluations.size() > out.size() || r.episodes.size() != r.evaluations.size())
    fail(m.source, "sent records that fit no chunk it was given");
  std::copy(r.evaluations.begin(), r.evaluations.end(), out.begin() + static_cast<std::ptrdiff_t>(r.first));
  std::move(r.episodes.begin(), r.episodes.end(), episodes_.begin() + static_cast<std::ptrdiff_t>(r.first));
  Worker& w = workers_[static_cast<std::size_t>(m.source)];
  --w.outstanding;
  w.evaluated += static_cast<long long>(r.evaluations.size());
  done += r.evaluations.size();
}

void FarmEvaluator::evaluate(std::span<const ga::Candidate> batch, std::span<ga::Evaluation> out) {
  const auto start = Clock::now();
  messaging_seconds_ = 0;
  bytes_ = 0;
  episodes_.assign(batch.size(), {});
  int total = 0;
  for (Worker& w : workers_) {
    total += w.threads;
    w.evaluated = 0;
  }
  Cursor cursor(batch.size(), total);

  // This rank's own threads take chunks too, beside the messaging of this thread.
  std::atomic<std::size_t> local_done{0};
  std::exception_ptr local_error;  // read once local_failed says it is written
  std::atomic<bool> local_failed{false};
  std::jthread local([&] {
    try {
      for (auto [first, size] = cursor.take(local_.threads); size > 0;
           std::tie(first, size) = cursor.take(local_.threads)) {
        local_.evaluator->evaluate(batch.subspan(first, size), out.subspan(first, size));
        if (const auto* kept = distributed::episodes(*local_.evaluator))
          std::copy(kept->begin(), kept->end(), episodes_.begin() + static_cast<std::ptrdiff_t>(first));
        local_done += size;
      }
    } catch (...) {
      local_error = std::current_exception();
      local_failed = true;
      cursor.close();
    }
  });
  struct CloseOnExit {
    Cursor& c;
    ~CloseOnExit() { c.close(); }  // an error here stops the local thread taking more
  } close_on_exit{cursor};

  std::size_t remote_done = 0;
  Backoff backoff;
  while (remote_done + local_done < batch.size() && !local_failed) {
    if (rcss::stop_requested())
      throw robocup::Interrupted(
          "interrupted: the MPI job is being stopped (by a signal, or because a rank ended: "
          "mpirun names it)");
    const auto poll = Clock::now();
    bool busy = false;
    for (int r = 1; r < job_.size(); ++r) {
      Worker& w = workers_[static_cast<std::size_t>(r)];
      while (w.outstanding < 2) {  // one chunk at work, one waiting: no idle gap between chunks
        const auto [first, size] = cursor.take(w.threads);
        if (size == 0) break;
        Bytes chunk = encode_chunk(setup_, first, batch.subspan(first, size));
        bytes_ += chunk.size();
        post(r, Tag::Chunk, std::move(chunk));
        ++w.outstanding;
        busy = true;
      }
    }
    for (Message m; receive(-1, m); busy = true) handle(m, out, remote_done);
    sends_done();
    messaging_seconds_ += since(poll);
    if (busy)
      backoff.busy();
    else
      backoff.idle();
  }
  local.join();
  if (local_failed) std::rethrow_exception(local_error);
  workers_[0].evaluated = static_cast<long long>(local_done);
  while (!sends_done()) ::usleep(10);
  seconds_ = since(start);
}

std::string FarmEvaluator::report() const {
  std::string s = "evaluations/s by rank:";
  char part[64];
  for (std::size_t r = 0; r < workers_.size(); ++r) {
    const double rate = seconds_ > 0 ? static_cast<double>(workers_[r].evaluated) / seconds_ : 0.0;
    // a tenth below 10: a rank playing rcssserver episodes evaluates less than one a second
    std::snprintf(part, sizeof part, " %zu:%.*f", r, rate < 10 ? 1 : 0, rate);
    s += part;
  }
  std::snprintf(part, sizeof part, "  messaging %.1f ms, %.0f kB", 1000 * messaging_seconds_,
                static_cast<double>(bytes_) / 1000);
  return s + part;
}

// ---- workers ----

int serve(Job&) {
  rcss::catch_interrupts();  // RoboCup workers stop their servers when mpirun ends the job
  std::optional<LocalEvaluator> local;
  std::uint64_t setup = 0;
  Backoff backoff;
  for (;;) {
    Message m;
    if (!receive(0, m)) {
      sends_done();
      if (rcss::stop_requested()) return 130;
      backoff.idle();
      continue;
    }
    backoff.busy();
    try {
      if (m.tag == Tag::Stop) break;
      if (m.tag == Tag::Setup) {
        const Setup s = decode_setup(m.bytes);
        local.reset();  // one evaluator at a time: its servers go before new ones start
        local = local_evaluator(experiment_of(s), s.threads, s.isolation);
        setup = s.id;
        post(0, Tag::Ready, encode(Ready{local->threads, local->isolation}));
        continue;
      }
      if (m.tag != Tag::Chunk) throw std::runtime_error("unexpected message from rank 0");
      const Chunk c = decode_chunk(m.bytes);
      if (!local || c.setup != setup) throw std::runtime_error("a chunk for an evaluator it was not given");
      std::vector<ga::Candidate> batch(c.chromosomes.size());
      for (std::size_t i = 0; i < batch.size(); ++i) batch[i] = {&c.chromosomes[i], c.seeds[i]};
      Records r;
      r.first = c.first;
      r.evaluations.resize(batch.size());
      local->evaluator->evaluate(batch, r.evaluations);
      const auto* kept = episodes(*local->evaluator);
      r.episodes = kept ? *kept : std::vector<std::vector<robocup::EpisodeLog>>(batch.size());
      post(0, Tag::Records, encode(r));
    } catch (const robocup::Interrupted&) {
      return 130;
    } catch (const std::exception& e) {
      post(0, Tag::Failure, encode_text(brain::printable(e.what(), 2000)));
    }
  }
  local.reset();
  while (!sends_done()) ::usleep(10);
  return 0;
}

}  // namespace distributed
