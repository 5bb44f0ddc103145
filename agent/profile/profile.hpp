// The player profile: every setting besides the rules that changes how a rule set plays, so
// that a rule set plays the same wherever it goes (trainer, `agent`, seeding, correlate). It
// travels at the head of its rule file (profile/rule_file.hpp) and reads as YAML:
//
//   profile: 2                     # the format's version (1, without `simulator`, is still read)
//   mode: emulation                # the skill set (thesis 6.3, Table 13): mode, actions,
//   actions: [Turn, Dash, Kick]    #   "Ball is Visible" premises, TowardBall/TowardGoal
//   visible_premise: false
//   toward_directions: false
//   opponent_premise: true         # optional: "Opponent is ..." premises (brain/vocabulary.hpp)
//   default_action: hunt1          # none | hunt1 | hunt2 | hunt3 (thesis Table 3)
//   unseen: complement             # how IS NOT reads an unseen object (brain/engine.hpp)
//   ties: first_rule               # which of equally supported actions wins
//   directional: false             # rcssserver only: dash and kick in the skill's direction (in
//                                  #   SimpleSoccer the simulator's robocup_emulation decides)
//   membership: default            # default | a YAML file beside the rule file | the functions
//   simulator:                     # the SimpleSoccer it was evolved in, every key (or none)
//     field: {length: 61, ...}
//
// `membership: default` means the shipped functions of the environment the rule set plays in
// (cells in SimpleSoccer, metres on rcssserver), as the trainer evaluates it. `simulator` makes
// a file copied alone play in the world it was evolved in (`trainer play` without --config).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "brain/engine.hpp"
#include "brain/membership.hpp"
#include "brain/skillset.hpp"
#include "simplesoccer/config.hpp"
#include "skills/player.hpp"

namespace brain {
class ConfigNode;
}
namespace YAML {
class Emitter;
}

namespace profile {

inline constexpr int kVersion = 2;

// The world a rule set was evolved in, as its profile records it (version 2 on): SimpleSoccer
// with its configuration, or none of SimpleSoccer (rcssserver, a hand-written file). Unknown for
// a version 1 profile or a file without one, which play in whatever SimpleSoccer they are given.
enum class World : std::uint8_t { Unknown, None, SimpleSoccer };

struct Profile {
  // The defaults are those of a rule file without a profile (README, "Player profile"): the
  // whole language in emulation mode, played as the chapter 4 experiments evolve (Goto Ball).
  brain::SkillSet skills = brain::SkillSet::full();
  skills::DefaultAction default_action = skills::DefaultAction::Hunt1;
  brain::Unseen unseen = brain::Unseen::Complement;
  brain::TieBreak ties = brain::TieBreak::FirstRule;
  bool directional = false;
  std::optional<brain::Membership> membership;  // none: the shipped functions of the environment
  std::string membership_source = "default";    // where they came from (not compared)
  World world = World::Unknown;
  simplesoccer::Config simulator;  // the SimpleSoccer it was evolved in, when world is SimpleSoccer

  friend bool operator==(const Profile& a, const Profile& b) {
    return a.skills == b.skills && a.default_action == b.default_action && a.unseen == b.unseen &&
           a.ties == b.ties && a.directional == b.directional && a.membership == b.membership &&
           a.world == b.world && (a.world != World::SimpleSoccer || a.simulator == b.simulator);
  }

  brain::EngineOptions engine() const;
  const brain::Membership& membership_in(brain::Environment env) const;
};

// The player's keys of a profile in the order they are written; version 2 adds kWorldKey
// after them. The world is not the player: differences() and value_of() leave it out.
inline const std::vector<std::string> kKeys{
    "profile",        "mode",   "actions", "visible_premise", "toward_directions",
    "default_action", "unseen", "ties",    "directional",     "membership"};
// Player keys that may be left out: a profile without one is the thesis's (opponent_premise
// false), so that rule files written before it still read the same.
inline const std::vector<std::string> kOptionalKeys{"opponent_premise"};
inline const std::string kWorldKey = "simulator";

// Reads a profile from a YAML mapping; a membership file it names is relative to `dir`. Every
// key is required, so that a profile says all it means; errors name the source, line and key.
Profile read_profile(const brain::ConfigNode& node, const std::filesystem::path& dir);

// The profile as YAML, read_profile's input; custom membership functions and the SimpleSoccer
// configuration are written out. A profile of unknown world is written as version 1, as read.
std::string to_yaml(const Profile& p);
// The same as a mapping into a larger document (a game's game.yaml).
void emit_profile(YAML::Emitter& out, const Profile& p);

// The keys (of kKeys) on which two profiles differ.
std::vector<std::string> differences(const Profile& a, const Profile& b);

// The value of one key, as to_yaml writes it (the membership as "default" or "custom").
std::string value_of(const Profile& p, const std::string& key);

}  // namespace profile
