// rcssserver pace against our evaluation, side by side in one run: a bare server whose player
// and trainer only answer (think) with (done), then RoboCupEvaluator episodes, each on 1 and 2
// servers. Every episode lasts the full 1200 cycles, so the cost per cycle is comparable.
// Needs RCSSSERVER (an rcssserver binary); without it nothing runs and the exit status is 0.
#include <benchmark/benchmark.h>
#include <poll.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "brain/membership.hpp"
#include "brain/rule_text.hpp"
#include "ga/chromosome.hpp"
#include "rcss/connection.hpp"
#include "robocup/evaluator.hpp"
#include "support/source_path.hpp"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr int kCycles = 1200;  // one episode: 120 s of game time
constexpr int kBatch = 8;      // candidates per evaluated batch

std::string g_binary;  // set by main from RCSSSERVER

// Per-repetition totals (cycles per second), by configuration, for the summary table.
std::map<std::string, std::vector<double>>& results() {
  static std::map<std::string, std::vector<double>> r;
  return r;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

rcss::ServerSettings server_settings() {
  std::ifstream in(test_support::source_path("server-configs/training.options"));
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return {g_binary, rcss::parse_options(text, "training.options")};
}

std::string message(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "unknown error";
  }
}

bool starts_with(std::string_view s, std::string_view head) { return s.substr(0, head.size()) == head; }

// One server with a do-nothing player and a trainer that only answers (think): the pace of
// rcssserver itself in synch mode, with the options and the two clients a pitch has.
class BareServer {
 public:
  explicit BareServer(const rcss::ServerSettings& settings)
      : server_(settings, rcss::free_base_port()),
        trainer_("127.0.0.1", static_cast<std::uint16_t>(server_.port() + 1)),
        player_("127.0.0.1", server_.port()) {
    join();
  }

  // Plays `cycles` game cycles from where the last call stopped; returns the seconds taken.
  double run(int cycles) {
    const int end = time_ + cycles;
    const auto t0 = Clock::now();
    while (time_ < end) pump();
    return seconds_since(t0);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("bare rcssserver (port " + std::to_string(server_.port()) + ") " + what +
                             "; its log ends:\n" + server_.log_tail());
  }

  void join() {
    const auto deadline = Clock::now() + 5s;
    for (bool ok = false; !ok;) {
      if (Clock::now() > deadline) fail("did not answer the trainer's init");
      trainer_.send("(init (version 19))");
      for (auto wait = 200ms; !ok; wait = 50ms) {  // stop reading at (init ok): nothing else is due
        const auto r = trainer_.receive(wait);
        if (!r) break;
        if (starts_with(*r, "(init ok"))
          ok = true;
        else if (starts_with(*r, "(error"))
          fail("refused the trainer: " + std::string(*r));
      }
    }
    trainer_.send("(ear on)");
    trainer_.send("(eye on)");
    // Before kick-off a round takes 50 ms whatever the clients do, so kick off as soon as the
    // player is in.
    for (auto next_init = Clock::now(); !player_in_;) {
      if (Clock::now() > deadline) fail("did not take the player");
      if (Clock::now() >= next_init) {
        player_.send("(init Bare (version 19))");
        next_init = Clock::now() + 300ms;
      }
      pump(100ms);
    }
    trainer_.send("(change_mode play_on)");
    while (time_ < 1) {
      if (Clock::now() > deadline) fail("did not kick off");
      pump();
    }
  }

  // Waits for datagrams on both links and answers them; fails after `timeout` of silence
  // when the player is in (a synch-mode server sends every cycle).
  void pump(std::chrono::milliseconds timeout = 2000ms) {
    pollfd fds[2] = {{trainer_.native_handle(), POLLIN, 0}, {player_.native_handle(), POLLIN, 0}};
    const int r = ::poll(fds, 2, static_cast<int>(timeout.count()));
    if (r < 0 && errno != EINTR) fail("could not be polled");
    if (r == 0 && player_in_) fail("sent nothing for " + std::to_string(timeout.count()) + " ms");
    if (fds[0].revents)
      while (const auto d = trainer_.receive(0ms))
        if (*d == "(think)") trainer_.send("(done)");
    if (fds[1].revents)
      while (const auto d = player_.receive(0ms)) {
        if (*d == "(think)") {
          player_.send("(done)");
        } else if (starts_with(*d, "(sense_body ")) {
          const char* b = d->data() + 12;
          std::from_chars(b, d->data() + d->size(), time_);
        } else if (starts_with(*d, "(init ")) {
          player_in_ = true;
        } else if (starts_with(*d, "(error")) {
          fail("refused the player: " + std::string(*d));
        }
      }
  }

  rcss::ServerProcess server_;
  rcss::Connection trainer_, player_;
  int time_ = 0;  // game time of the player's last sense_body
  bool player_in_ = false;
};

// Bare pace: arg = servers, each with its own thread; an iteration is 1200 cycles on every one.
void BM_BarePace(benchmark::State& state) {
  if (g_binary.empty()) return state.SkipWithError("RCSSSERVER is not set");
  const int servers = static_cast<int>(state.range(0));
  std::vector<std::unique_ptr<BareServer>> pool;
  try {
    const rcss::ServerSettings settings = server_settings();
    for (int k = 0; k < servers; ++k) pool.push_back(std::make_unique<BareServer>(settings));
  } catch (const std::exception& e) {
    return state.SkipWithError(e.what());
  }
  double total = 0;
  for (auto _ : state) {
    std::vector<std::exception_ptr> errors(pool.size());
    const auto t0 = Clock::now();
    {
      std::vector<std::jthread> threads;
      for (std::size_t k = 0; k < pool.size(); ++k)
        threads.emplace_back([&, k] {
          try {
            pool[k]->run(kCycles);
          } catch (...) {
            errors[k] = std::current_exception();
          }
        });
    }
    const double wall = seconds_since(t0);
    for (const std::exception_ptr& error : errors)
      if (error) return state.SkipWithError(message(error).c_str());
    state.SetIterationTime(wall);
    total += wall;
  }
  const double iterations = static_cast<double>(state.iterations());
  const double cycles_per_s = servers * kCycles * iterations / total;
  state.counters["s_per_1200"] = total / iterations;
  state.counters["cycles_per_s"] = cycles_per_s;
  state.counters["per_server"] = cycles_per_s / servers;
  results()["bare/" + std::to_string(servers)].push_back(cycles_per_s);
}
BENCHMARK(BM_BarePace)->Arg(1)->Arg(2)->Iterations(8)->UseManualTime()->Unit(benchmark::kMillisecond);

// Turns on the spot for the whole episode: Turn Left when the rule fires, Hunt3's random turn
// otherwise, so it never scores, never sends the ball out and never idles (1200 cycles).
const char* kTurner = "if Ball is Far then Turn Left\n";

// Our evaluation: arg = servers; an iteration evaluates a batch of kBatch candidates.
void BM_Evaluation(benchmark::State& state) {
  if (g_binary.empty()) return state.SkipWithError("RCSSSERVER is not set");
  const int servers = static_cast<int>(state.range(0));
  robocup::RoboCupSetup setup;
  setup.player.membership = brain::default_membership(brain::Environment::RoboCup);
  setup.player.default_action = skills::DefaultAction::Hunt3;
  setup.servers = servers;
  std::atomic<bool> stop{false};
  std::unique_ptr<robocup::RoboCupEvaluator> ev;
  const brain::RuleSet rules = brain::parse_rules(kTurner, "bench rules", brain::SkillSet::chapter4());
  const ga::Chromosome chromosome = ga::encode(rules);
  try {
    setup.pitch.server = server_settings();
    ev = std::make_unique<robocup::RoboCupEvaluator>(setup, stop);
    // Warm-up: one evaluation per pitch starts every server outside the timed region.
    for (int k = 0; k < servers; ++k) {
      const ga::Evaluation e = ev->evaluate_rules(rules, static_cast<std::uint64_t>(k), k);
      if (e.ticks != kCycles)
        return state.SkipWithError(
            ("warm-up episode lasted " + std::to_string(static_cast<int>(e.ticks)) + " cycles, not 1200")
                .c_str());
    }
  } catch (const std::exception& e) {
    return state.SkipWithError(e.what());
  }
  std::vector<ga::Candidate> batch(kBatch);
  std::vector<ga::Evaluation> out(kBatch);
  std::uint64_t seed = 100;
  double total = 0, cycles = 0;
  const int restarts0 = ev->restarts();
  for (auto _ : state) {
    for (ga::Candidate& c : batch) c = {&chromosome, seed++};
    const auto t0 = Clock::now();
    try {
      ev->evaluate(batch, out);
    } catch (const std::exception& e) {
      return state.SkipWithError(e.what());
    }
    const double wall = seconds_since(t0);
    for (const ga::Evaluation& e : out) {
      if (e.ticks != kCycles)
        return state.SkipWithError(
            ("an episode lasted " + std::to_string(static_cast<int>(e.ticks)) + " cycles, not 1200").c_str());
      cycles += e.ticks;
    }
    state.SetIterationTime(wall);
    total += wall;
  }
  const double evaluations = kBatch * static_cast<double>(state.iterations());
  const double cycles_per_s = cycles / total;
  state.counters["s_per_eval"] = total * servers / evaluations;  // one pitch's time per evaluation
  state.counters["evals_per_min"] = evaluations / total * 60;
  state.counters["cycles_per_s"] = cycles_per_s;
  state.counters["restarts"] = ev->restarts() - restarts0;  // a restart's server start is timed
  // Against the bare pace measured so far in this run (all of it unless repetitions interleave).
  const auto bare = results().find("bare/" + std::to_string(servers));
  if (bare != results().end()) state.counters["ratio_to_bare"] = cycles_per_s / median(bare->second);
  results()["eval/" + std::to_string(servers)].push_back(cycles_per_s);
}
BENCHMARK(BM_Evaluation)->Arg(1)->Arg(2)->Iterations(2)->UseManualTime()->Unit(benchmark::kMillisecond);

void print_summary() {
  const auto value = [](const std::string& key) {
    const auto it = results().find(key);
    return it == results().end() ? 0.0 : median(it->second);
  };
  const double b1 = value("bare/1"), b2 = value("bare/2"), e1 = value("eval/1"), e2 = value("eval/2");
  const auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
  std::printf("\nSummary (total cycles/s, median over repetitions; 1200 cycles per episode)\n");
  std::printf("  %-22s %12s %12s %10s\n", "", "1 server", "2 servers", "2 vs 1");
  std::printf("  %-22s %12.0f %12.0f %10.2f\n", "bare pace", b1, b2, ratio(b2, b1));
  std::printf("  %-22s %12.0f %12.0f %10.2f\n", "evaluation", e1, e2, ratio(e2, e1));
  std::printf("  %-22s %12.2f %12.2f\n", "ratio evaluation/bare", ratio(e1, b1), ratio(e2, b2));
  std::printf("  %-22s %12.3f %12.3f\n", "s per eval (1 pitch)", ratio(kCycles, e1),
              ratio(2.0 * kCycles, e2));
  std::printf("  %-22s %12.0f %12.0f\n", "evaluations per min", ratio(60.0 * e1, kCycles),
              ratio(60.0 * e2, kCycles));
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  const char* env = std::getenv("RCSSSERVER");
  if (!env || !*env) {
    std::printf(
        "bench_robocup: RCSSSERVER is not set; set it to an rcssserver binary to measure. Nothing run.\n");
    return 0;
  }
  try {
    g_binary = rcss::server_binary(env);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_robocup: %s\n", e.what());
    return 1;
  }
  spdlog::set_level(spdlog::level::warn);
  benchmark::RunSpecifiedBenchmarks();
  print_summary();
  benchmark::Shutdown();
  return 0;
}
