// The `agent` command: one fuzzy rule-based player on an rcssserver.
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <iostream>
#include <optional>

#include "brain/engine.hpp"
#include "brain/membership.hpp"
#include "brain/text_io.hpp"
#include "profile/rule_file.hpp"
#include "rcss/client.hpp"
#include "rcss/commands.hpp"
#include "rcss/interrupt.hpp"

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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Play a fuzzy rule set as one player on an rcssserver"};
  rcss::ClientOptions client;
  rcss::SessionConfig session;
  std::string ruleset, level = "info";
  double timeout = 3;
  app.add_option("--host", client.host, "server host")->capture_default_str();
  app.add_option("--port", client.port, "server player port")->capture_default_str();
  app.add_option("--team", session.team, "team name (1-15 of + - . / 0-9 : A-Z _ a-z ...)")->required();
  app.add_option("--ruleset", ruleset, "rule set file")->required()->check(CLI::ExistingFile);
  app.add_option("--version", session.version, "protocol version")
      ->check(CLI::Range(7, 19))
      ->capture_default_str();
  app.add_flag("--goalie", session.goalie, "join as the team's goalie");
  app.add_option("--log-level", level, "trace | debug | info | warn | error | off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}))
      ->capture_default_str();
  app.add_option("--seed", session.seed, "seed of the random hunt turns")->capture_default_str();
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
      ->check(CLI::ExistingFile);
  app.add_option("--timeout", timeout, "seconds without an answer before giving up")
      ->check(CLI::Range(0.1, 600.0))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (directional || straight) overrides.directional = directional;

  spdlog::set_level(spdlog::level::from_str(level));
  if (!rcss::valid_team_name(session.team)) {
    std::cerr << "agent: error: team name '" << session.team << "' is not accepted by rcssserver\n";
    return 2;
  }
  client.init_timeout = client.silence_timeout = std::chrono::milliseconds(static_cast<long>(timeout * 1000));
  try {
    profile::RuleFile file = profile::load_rule_file(ruleset);
    profile::Profile& p = file.profile;
    const std::string overridden = apply(overrides, file.has_profile, p);
    spdlog::info("plays {}: default action {}, mode {}, membership {}, directional {} ({}{})", ruleset,
                 profile::value_of(p, "default_action"), profile::value_of(p, "mode"), membership_origin(p),
                 profile::value_of(p, "directional"),
                 file.has_profile ? "the file's profile" : "defaults: the file has no profile", overridden);
    const brain::Engine engine(file.rules, p.membership_in(brain::Environment::RoboCup), p.engine());
    session.default_action = p.default_action;
    session.directional = p.directional;
    rcss::Session player(engine, session);
    rcss::catch_interrupts();
    const rcss::ClientResult r = rcss::run_client(player, client, rcss::stop_requested());
    const int code = rcss::exit_code(r.outcome);
    if (code == 0)
      spdlog::info("{} ({} cycles, {} commands)", r.message, player.stats().cycles,
                   player.stats().body_commands);
    else
      std::cerr << "agent: error: " << brain::printable(r.message, 2000) << "\n";
    return code;
  } catch (const std::exception& e) {
    std::cerr << "agent: error: " << brain::printable(e.what(), 2000) << "\n";
    return 1;
  }
}
