// One rcssserver cycle of the agent: decode a captured v19 sense_body and see, update the
// world model (localisation included) and decide once on (think). Target: <= 10 us a cycle.
#include <benchmark/benchmark.h>

#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "brain/rule_text.hpp"
#include "rcss/localise.hpp"
#include "rcss/session.hpp"
#include "support/source_path.hpp"
#include "team/formation.hpp"
#include "team/tactics.hpp"

namespace {

// sense_body, see and think of cycle 4 in the v19 capture (the see has 24 flags, ball, line).
std::vector<std::string> cycle_messages() {
  std::ifstream in(test_support::source_path("tests/rcss/fixtures/player_init_v19.txt"));
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);)
    for (const char* head : {"(sense_body 4 ", "(see 4 "})
      if (line.find(head) != std::string::npos) out.push_back(line.substr(line.find('(')));
  if (out.size() != 2) throw std::runtime_error("fixture player_init_v19.txt not found");
  out.push_back("(think)");
  return out;
}

const brain::Engine& engine() {
  static const brain::RuleSet rules =
      brain::load_rules(test_support::source_path("rulesets/thesis-robocup.rules"));
  static const brain::Engine e(rules, brain::default_membership(brain::Environment::RoboCup));
  return e;
}

void BM_Cycle(benchmark::State& state) {
  const auto msgs = cycle_messages();
  rcss::Session session(engine(), {});
  std::vector<std::string> out;
  session.handle("(init l 1 before_kick_off)", out);
  session.handle("(hear 0 referee play_on)", out);
  for (auto _ : state) {
    for (const std::string& m : msgs) session.handle(m, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Cycle)->Unit(benchmark::kMicrosecond);

// The same cycle for a whole team in one process (agent --players 11): eleven sessions with
// their roles, on a see that also shows ten players, as a match's sees do. Target: <= 200 us.
// `at_ball`: the uniform number whose see puts the ball at its feet with an opponent 3 m off,
// so that it searches its shot, passes and dribbles (0: none). `ours`: the others see a
// teammate at the ball, so that the midfielders and forwards get open.
void team_cycle(benchmark::State& state, int at_ball, bool ours = false) {
  std::vector<std::string> msgs = cycle_messages();
  std::string players;
  for (int u = 2; u <= 11; ++u)
    players += " ((p \"" + std::string(u % 2 ? "FuzzySoccer" : "HELIOS_base") + "\" " + std::to_string(u) +
               ") " + std::to_string(5 + 2 * u) + " " + std::to_string(-40 + 7 * u) + " 0 0 " +
               std::to_string(10 * u) + " 0)";
  msgs[1].insert(msgs[1].size() - 1, players);
  std::vector<std::string> pressed = msgs;
  const std::string ball = "((b) 9 -36 -0.36 -1.2)";
  const std::size_t at = pressed[1].find(ball);
  if (at == std::string::npos) throw std::runtime_error("the fixture's ball moved");
  pressed[1].replace(at, ball.size(), "((b) 0.5 0 0 0) ((p \"HELIOS_base\" 1) 3 100 0 0 0 0)");
  std::vector<std::unique_ptr<team::Tactics>> tactics;
  std::vector<std::unique_ptr<rcss::Session>> team;
  std::vector<std::string> out;
  for (int u = 1; u <= team::kTeamSize; ++u) {
    rcss::SessionConfig c;
    c.goalie = u == 1;
    c.default_action = skills::DefaultAction::None;
    tactics.push_back(std::make_unique<team::Tactics>(team::default_formation(), true));
    team.push_back(std::make_unique<rcss::Session>(engine(), c, tactics.back().get()));
    team.back()->handle("(init l " + std::to_string(u) + " before_kick_off)", out);
    team.back()->handle("(hear 0 referee play_on)", out);
  }
  std::vector<std::vector<std::string>> seen(team.size() + 1, msgs);
  seen[static_cast<std::size_t>(at_ball)] = pressed;
  for (int u = 1; ours && u <= team::kTeamSize; ++u)
    if (u != at_ball) {  // a number none of the see's players wears
      const std::string mate = "((p \"FuzzySoccer\" " + std::to_string(u == 4 ? 6 : 4) + ") 9.2 -36 0 0 0 0)";
      std::string& see = seen[static_cast<std::size_t>(u)][1];
      see.replace(see.find(ball), ball.size(), ball + " " + mate);
    }
  for (auto _ : state) {
    for (std::size_t u = 1; u <= team.size(); ++u)
      for (const std::string& m : seen[u]) team[u - 1]->handle(m, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_TeamCycle(benchmark::State& state) { team_cycle(state, 0); }
BENCHMARK(BM_TeamCycle)->Unit(benchmark::kMicrosecond);

// The same with one field player pressed at the ball: its heaviest decision. Target: <= 200 us.
void BM_TeamCycleAtTheBall(benchmark::State& state) { team_cycle(state, 7); }
BENCHMARK(BM_TeamCycleAtTheBall)->Unit(benchmark::kMicrosecond);

// The same with the ball ours: the players off it get open. Target: <= 200 us.
void BM_TeamCycleOurBall(benchmark::State& state) { team_cycle(state, 7, true); }
BENCHMARK(BM_TeamCycleOurBall)->Unit(benchmark::kMicrosecond);

void BM_DecodeSee(benchmark::State& state) {
  const auto msgs = cycle_messages();
  rcss::Decoder d;
  for (auto _ : state) benchmark::DoNotOptimize(d.decode(msgs[1]).objects.size());
}
BENCHMARK(BM_DecodeSee)->Unit(benchmark::kMicrosecond);

void BM_Localise(benchmark::State& state) {
  const auto msgs = cycle_messages();
  rcss::Decoder d;
  const rcss::Message& m = d.decode(msgs[1]);
  const rcss::NoiseModel noise;
  for (auto _ : state) benchmark::DoNotOptimize(rcss::localise(m.objects, noise, nullptr).pose.x);
}
BENCHMARK(BM_Localise)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
