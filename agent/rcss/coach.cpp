#include "rcss/coach.hpp"

#include <algorithm>

#include "brain/text_io.hpp"
#include "rcss/connection.hpp"
#include "rcss/messages.hpp"

namespace rcss {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr std::string_view kChanged = "(ok change_player_type ";  // then "UNUM TYPE)"

bool starts(std::string_view text, std::string_view head) { return text.substr(0, head.size()) == head; }

std::chrono::milliseconds left(Clock::time_point deadline) {
  return std::max(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()), 1ms);
}

}  // namespace

CoachResult run_coach(const CoachOptions& o, const TypeChoice& choose) {
  Connection c(o.host, o.port);
  Decoder decoder;
  const std::string where = o.host + ":" + std::to_string(o.port);
  bool joined = false;
  int offered = -1;  // player_param's player_types
  std::vector<PlayerPhysics> types;
  std::vector<bool> seen;
  const auto complete = [&] { return offered > 0 && std::count(seen.begin(), seen.end(), true) == offered; };
  // join, then read the types on offer
  for (const auto deadline = Clock::now() + o.timeout; Clock::now() < deadline && !complete();) {
    if (!joined) c.send("(init " + o.team + " (version 19))");
    const auto msg = c.receive(joined ? left(deadline) : std::min(left(deadline), 300ms));
    if (!msg) continue;
    if (starts(*msg, "(error"))
      return {false, "rcssserver refused the online coach at " + where + ": " + brain::printable(*msg, 200)};
    if (starts(*msg, "(init")) {
      joined = true;
      continue;
    }
    const Message& m = decoder.decode(*msg);
    if (m.kind == Message::Kind::PlayerParam) {
      offered = std::clamp(static_cast<int>(m.param("player_types", 18)), 1, 64);
      types.resize(static_cast<std::size_t>(offered));
      seen.resize(static_cast<std::size_t>(offered), false);
    } else if (m.kind == Message::Kind::PlayerType && m.unum >= 0 && m.unum < offered) {
      types[static_cast<std::size_t>(m.unum)] = read_physics(m);
      seen[static_cast<std::size_t>(m.unum)] = true;
    }
  }
  if (!joined) return {false, "no answer from the online-coach port " + where};
  std::string said;
  int changed = 0;
  if (!complete()) {
    said = "rcssserver sent " + std::to_string(std::count(seen.begin(), seen.end(), true)) + " of " +
           std::to_string(offered) + " player types";
  } else {
    const std::vector<std::pair<int, int>> choice = choose(types);
    for (const auto& [unum, type] : choice)
      c.send("(change_player_type " + std::to_string(unum) + " " + std::to_string(type) + ")");
    // every change is answered: (ok change_player_type U T), or a warning or error saying why not
    int answered = 0;
    for (const auto deadline = Clock::now() + o.timeout;
         answered < static_cast<int>(choice.size()) && Clock::now() < deadline;) {
      const auto msg = c.receive(left(deadline));
      if (!msg) continue;
      if (starts(*msg, kChanged)) {
        ++answered;
        ++changed;
        said += (said.empty() ? "" : ", ") +
                brain::printable(msg->substr(kChanged.size(), msg->find(')') - kChanged.size()), 40);
      } else if (starts(*msg, "(warning") || starts(*msg, "(error")) {
        ++answered;
        said += (said.empty() ? "" : ", ") + brain::printable(*msg, 100);
      }
    }
    if (answered < static_cast<int>(choice.size()))
      said += ", " + std::to_string(static_cast<int>(choice.size()) - answered) + " changes unanswered";
  }
  c.send("(bye)");
  // what the server sent before it saw the bye (in synch mode it may send every cycle)
  for (const auto deadline = Clock::now() + 1s; Clock::now() < deadline && c.receive(200ms);) {
  }
  return {changed > 0, said};
}

}  // namespace rcss
