// The `agent` command: one fuzzy rule-based player on an rcssserver, or a team of them
// (--players / --unums) with a formation, a goalkeeper and set plays.
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "brain/engine.hpp"
#include "brain/membership.hpp"
#include "brain/text_io.hpp"
#include "cli/cli.hpp"
#include "profile/rule_file.hpp"
#include "rcss/client.hpp"
#include "rcss/coach.hpp"
#include "rcss/commands.hpp"
#include "rcss/interrupt.hpp"
#include "team/formation.hpp"
#include "team/tactics.hpp"

namespace {

// What the player plays, flag overrides applied: the start-up line says which setting came
// from where.
struct Overrides {
  std::optional<std::string> default_action, membership;
  std::optional<bool> directional;
};

std::string apply(const Overrides& o, bool has_profile, profile::Profile& p) {
  std::string said;
  const auto note = [&](const std::string& key, const std::string& was) {
    said += ", --" + key + " overrides the " + (has_profile ? "profile's " : "default ") + was;
  };
  const std::string origin = p.membership_source;
  if (o.default_action) {
    note("default-action", profile::value_of(p, "default_action"));
    p.default_action = *skills::kDefaultActionWords.parse(*o.default_action);
  }
  if (o.directional) {
    note(*o.directional ? "directional" : "no-directional",
         "directional " + profile::value_of(p, "directional"));
    p.directional = *o.directional;
  }
  if (o.membership) {
    note("membership", "membership " + origin);
    p.membership = brain::load_membership(*o.membership);
    p.membership_source = *o.membership;
  }
  return said;
}

std::string membership_origin(const profile::Profile& p) {
  return p.membership ? p.membership_source : "default (rulesets/membership/robocup.yaml)";
}

// "1-11" or "1,3,5-7": uniform numbers in joining order, each once.
std::vector<int> parse_unums(const std::string& text) {
  std::vector<int> out;
  const auto number = [&](std::string_view w) {
    int n = 0;
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), n);
    if (ec != std::errc{} || end != w.data() + w.size() || n < 1 || n > team::kTeamSize)
      throw std::invalid_argument("--unums: '" + std::string(w) + "' is not a uniform number 1-11");
    return n;
  };
  std::string_view rest = text;
  while (!rest.empty()) {
    const std::string_view item = rest.substr(0, rest.find(','));
    rest.remove_prefix(std::min(rest.size(), item.size() + 1));
    const std::size_t dash = item.find('-');
    const int lo = number(item.substr(0, dash)),
              hi = dash == std::string_view::npos ? lo : number(item.substr(dash + 1));
    if (hi < lo) throw std::invalid_argument("--unums: range '" + std::string(item) + "' runs backwards");
    for (int u = lo; u <= hi; ++u) {
      if (std::find(out.begin(), out.end(), u) != out.end())
        throw std::invalid_argument("--unums: " + std::to_string(u) + " is named twice");
      out.push_back(u);
    }
  }
  if (out.empty()) throw std::invalid_argument("--unums: no uniform number given");
  return out;
}

struct Team {
  std::vector<int> unums;
  std::string formation, goalie_ruleset;
  int coach_port = -1;  // -1: the player port + 2; 0: no coach
};

// Before the first kick-off the online coach puts our players on the fastest player types
// (team::choose_types); without it they play the types rcssserver hands out by joining order.
// It asks for all eleven numbers, so that the process of a split team that joins last can
// choose for the whole team (a number not in the game is refused with a warning). True when it
// changed at least one type.
bool coach(const Team& t, const team::Formation& formation, const std::string& name,
           const rcss::ClientOptions& client) {
  std::vector<int> all(team::kTeamSize);
  for (int u = 1; u <= team::kTeamSize; ++u) all[static_cast<std::size_t>(u - 1)] = u;
  rcss::CoachOptions o;
  o.host = client.host;
  o.port = static_cast<std::uint16_t>(t.coach_port > 0 ? t.coach_port : client.port + 2);
  o.team = name;
  const rcss::CoachResult r = rcss::run_coach(o, [&](const std::vector<rcss::PlayerPhysics>& types) {
    return team::choose_types(formation, all, types);
  });
  if (r.ok)
    spdlog::info("coach: player types (number type) {}", r.message);
  else
    spdlog::warn("coach: {}; the players keep the types rcssserver gave them", r.message);
  return r.ok;
}

// --coach-only: the coach alone, for a team whose players joined from other processes (a mixed
// team of ours and helios-base's, say): once they are all in, it picks every number's type.
int coach_only(const Team& t, const std::string& name, const rcss::ClientOptions& client) {
  const team::Formation formation =
      t.formation.empty() ? team::default_formation() : team::load_formation(t.formation);
  return coach(t, formation, name, client) ? cli::kSuccess : cli::kFailure;
}

// Several players in this process, one session each on one thread (rcss::run_team).
int play_team(const Team& t, const rcss::SessionConfig& base, const rcss::ClientOptions& client,
              const profile::RuleFile& file, const std::string& ruleset) {
  const team::Formation formation =
      t.formation.empty() ? team::default_formation() : team::load_formation(t.formation);
  const profile::Profile& p = file.profile;
  const brain::Engine engine(file.rules, p.membership_in(brain::Environment::RoboCup), p.engine());
  // the keeper is hand-coded unless it is given a rule file of its own
  const bool keeper_rules = !t.goalie_ruleset.empty() && t.goalie_ruleset != "none";
  std::optional<profile::RuleFile> keeper_file;
  std::optional<brain::Engine> keeper_engine;
  if (keeper_rules) {
    keeper_file = profile::load_rule_file(t.goalie_ruleset);
    keeper_engine.emplace(keeper_file->rules, keeper_file->profile.membership_in(brain::Environment::RoboCup),
                          keeper_file->profile.engine());
  }
  const brain::Engine& keeper = keeper_engine ? *keeper_engine : engine;
  const bool shoots = std::any_of(file.rules.rules.begin(), file.rules.rules.end(), [](const brain::Rule& r) {
    return r.consequent.action == brain::Action::Shoot;
  });
  std::vector<std::unique_ptr<team::Tactics>> tactics;
  std::vector<std::unique_ptr<rcss::Session>> sessions;
  std::vector<rcss::Session*> players;
  for (int u : t.unums) {
    rcss::SessionConfig c = base;
    c.goalie = u == formation.goalkeeper;
    c.seed = base.seed + static_cast<std::uint64_t>(u);
    c.default_action = skills::DefaultAction::None;  // an idle rule set leaves the cycle to the team
    tactics.push_back(std::make_unique<team::Tactics>(formation, c.goalie && keeper_rules, shoots));
    sessions.push_back(std::make_unique<rcss::Session>(c.goalie ? keeper : engine, c, tactics.back().get()));
    players.push_back(sessions.back().get());
  }
  spdlog::info(
      "team {}: {} players ({}), formation {}, rule set {}{}, goalkeeper {}", base.team, t.unums.size(),
      t.unums.front() == t.unums.back()
          ? std::to_string(t.unums.front())
          : std::to_string(t.unums.front()) + "..." + std::to_string(t.unums.back()),
      formation.name, ruleset, shoots ? " (with Shoot rules: it holds the ball in their final third)" : "",
      formation.goalkeeper == 0 ? "none"
      : keeper_rules            ? "plays " + t.goalie_ruleset
                                : "hand-coded");
  rcss::catch_interrupts();
  rcss::ClientOptions options = client;
  if (t.coach_port != 0) options.joined = [&] { coach(t, formation, base.team, client); };
  const std::vector<rcss::ClientResult> results = rcss::run_team(players, options, rcss::stop_requested());
  int code = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const rcss::Session& s = *sessions[i];
    const team::TacticsStats& st = tactics[i]->stats();
    const int expected = t.unums[i];
    if (s.connected() && s.world().unum() != expected)
      spdlog::warn("player {} joined as number {}: the server numbers players in the order they join",
                   expected, s.world().unum());
    if (const int status = rcss::exit_code(results[i].outcome); status == cli::kFailure) {
      spdlog::error("player {}: {}", expected, brain::printable(results[i].message, 2000));
      code = status;
      continue;
    } else if (code == 0) {
      code = status;  // 130 when interrupted
    }
    spdlog::info(
        "player {}: {} ({} cycles, {} commands, {} neck turns; chaser {}, receiver {}, cover {}, "
        "marking {}, support {}, keeper {}, set-play taker {}, keeping away {}, searching {}, "
        "catch tries {}, tackles {}, of them fouls {}, frozen by its tackles {}, kicks of its own {}, "
        "of them in two {}, dribbles {}, holds {}, passes in play {}, clearances {}, shots {}, "
        "rule-set decisions {}, of them kicks {})",
        expected, results[i].message, s.stats().cycles, s.stats().body_commands, s.stats().neck_commands,
        st.chaser, st.receiver, st.cover, st.mark, st.support, st.keeper, st.taker, st.keep_away, st.search,
        st.catch_tries, st.tackles, st.fouls, st.frozen, st.kicks, st.kicks_in_two, st.dribbles, st.holds,
        st.passes, st.clears, st.shots, s.stats().decisions, s.stats().rule_kicks);
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Play a fuzzy rule set as one player on an rcssserver, or as a team of them"};
  cli::add_version(app, "agent");
  rcss::ClientOptions client;
  rcss::SessionConfig session;
  std::string ruleset, level = "info";
  double timeout = 3;
  app.add_option("--host", client.host, "server host")->capture_default_str();
  app.add_option("--port", client.port, "server player port")->capture_default_str();
  app.add_option("--team", session.team, "team name (1-15 of + - . / 0-9 : A-Z _ a-z ...)")->required();
  CLI::Option* ruleset_option =
      app.add_option("--ruleset", ruleset, "rule set file (required, except with --coach-only)")
          ->transform(cli::data_file());
  app.add_option("--client-version", session.version, "the rcssserver protocol version to speak")
      ->check(CLI::Range(7, 19))
      ->capture_default_str();
  app.add_flag("--goalie", session.goalie, "join as the team's goalie");
  app.add_option("--log-level", level, "what is logged to standard error")
      ->transform(cli::log_level())
      ->capture_default_str();
  app.add_option("--seed", session.seed, "seed of the random hunt turns")
      ->check(cli::seed())
      ->capture_default_str();
  app.add_option("--reconnect", session.reconnect_unum, "rejoin as this uniform number")
      ->check(CLI::Range(1, 11));
  app.add_flag("--gaussian-see", session.gaussian_see, "ask a v19 server for gaussian see noise");
  Overrides overrides;
  app.add_option("--default-action", overrides.default_action,
                 "instead of the profile's: none | hunt1 | hunt2 | hunt3")
      ->check(CLI::IsMember({"none", "hunt1", "hunt2", "hunt3"}));
  bool directional = false, straight = false;
  CLI::Option* on =
      app.add_flag("--directional", directional,
                   "instead of the profile's: dash and kick in the skill's direction (not thesis)");
  app.add_flag("--no-directional", straight,
               "instead of the profile's: turn, then dash and kick straight ahead")
      ->excludes(on);
  app.add_option("--membership", overrides.membership, "instead of the profile's: YAML membership functions")
      ->transform(cli::data_file());
  app.add_option("--timeout", timeout, "seconds without an answer before giving up")
      ->check(CLI::Range(0.1, 600.0))
      ->capture_default_str();
  int players = 0;
  std::string unums;
  Team team_options;
  CLI::Option* count = app.add_option("--players", players, "play a team of N players (uniform numbers 1..N)")
                           ->check(CLI::Range(1, team::kTeamSize));
  CLI::Option* numbers =
      app.add_option("--unums", unums, "play a team of these uniform numbers, e.g. 2-11 (join after 1)")
          ->excludes(count);
  app.add_option("--formation", team_options.formation,
                 "team: formation YAML (default: server-configs/formation-442.yaml)")
      ->transform(cli::data_file());
  app.add_option("--goalie-ruleset", team_options.goalie_ruleset,
                 "team: a rule set file for the goalkeeper (default: none, the hand-coded keeper)");
  app.add_option("--coach-port", team_options.coach_port,
                 "team: the server's online-coach port, whose coach picks our player types (default: "
                 "--port + 2; 0: no coach)")
      ->check(CLI::Range(0, 65535));
  bool only_coach = false;
  app.add_flag("--coach-only", only_coach,
               "join only as the team's online coach, put all eleven on the player types it picks for "
               "the formation, and exit (for a team whose players joined from other processes)")
      ->excludes(count)
      ->excludes(numbers);
  if (const auto status = cli::parse(app, "agent", argc, argv)) return *status;
  const bool as_team = count->count() > 0 || numbers->count() > 0;
  if (only_coach && (session.goalie || session.reconnect_unum > 0 || !team_options.goalie_ruleset.empty() ||
                     team_options.coach_port == 0))
    return cli::usage_error(
        "agent", "--coach-only takes no --goalie, --reconnect, --goalie-ruleset or --coach-port 0");
  if (!only_coach && ruleset_option->count() == 0) return cli::usage_error("agent", "--ruleset is required");
  if (as_team && (session.goalie || session.reconnect_unum > 0))
    return cli::usage_error("agent",
                            "--goalie and --reconnect are for one player; a team's goalkeeper is its "
                            "formation's");
  if (!as_team && !only_coach &&
      (!team_options.formation.empty() || !team_options.goalie_ruleset.empty() ||
       team_options.coach_port >= 0))
    return cli::usage_error("agent",
                            "--formation, --goalie-ruleset and --coach-port need --players, --unums or "
                            "--coach-only");
  if (team_options.goalie_ruleset != "none" && !team_options.goalie_ruleset.empty()) {
    team_options.goalie_ruleset = cli::find_data(team_options.goalie_ruleset);
    if (!std::filesystem::is_regular_file(team_options.goalie_ruleset))
      return cli::usage_error("agent",
                              "--goalie-ruleset: no file " + team_options.goalie_ruleset + " (or say none)");
  }
  if (directional || straight) overrides.directional = directional;
  if (as_team) try {
      team_options.unums =
          count->count() > 0 ? parse_unums("1-" + std::to_string(players)) : parse_unums(unums);
    } catch (const std::invalid_argument& e) {
      return cli::usage_error("agent", e.what());
    }

  cli::set_up_logging("agent", level);
  if (!rcss::valid_team_name(session.team))
    return cli::usage_error("agent",
                            "--team: team name '" + session.team + "' is not accepted by rcssserver");
  client.init_timeout = client.silence_timeout = std::chrono::milliseconds(static_cast<long>(timeout * 1000));
  if (only_coach) try {
      return coach_only(team_options, session.team, client);
    } catch (const std::exception& e) {
      spdlog::error("{}", brain::printable(e.what(), 2000));
      return cli::kFailure;
    }
  try {
    profile::RuleFile file = profile::load_rule_file(ruleset);
    profile::Profile& p = file.profile;
    const std::string overridden = apply(overrides, file.has_profile, p);
    spdlog::info("plays {}: default action {}, mode {}, membership {}, directional {} ({}{})", ruleset,
                 profile::value_of(p, "default_action"), profile::value_of(p, "mode"), membership_origin(p),
                 profile::value_of(p, "directional"),
                 file.has_profile ? "the file's profile" : "defaults: the file has no profile", overridden);
    session.default_action = p.default_action;
    session.directional = p.directional;
    if (as_team) return play_team(team_options, session, client, file, ruleset);
    const brain::Engine engine(file.rules, p.membership_in(brain::Environment::RoboCup), p.engine());
    rcss::Session player(engine, session);
    rcss::catch_interrupts();
    const rcss::ClientResult r = rcss::run_client(player, client, rcss::stop_requested());
    const int code = rcss::exit_code(r.outcome);
    if (code != cli::kFailure)
      spdlog::info("{} ({} cycles, {} commands)", r.message, player.stats().cycles,
                   player.stats().body_commands);
    else
      spdlog::error("{}", brain::printable(r.message, 2000));
    return code;
  } catch (const std::exception& e) {
    spdlog::error("{}", brain::printable(e.what(), 2000));
    return cli::kFailure;
  }
}
