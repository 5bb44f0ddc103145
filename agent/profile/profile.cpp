#include "profile/profile.hpp"

#include "brain/config_reader.hpp"
#include "brain/text_io.hpp"

namespace profile {

brain::EngineOptions Profile::engine() const {
  brain::EngineOptions e;
  e.mode = skills.mode;
  e.unseen = unseen;
  e.ties = ties;
  return e;
}

const brain::Membership& Profile::membership_in(brain::Environment env) const {
  return membership ? *membership : brain::default_membership(env);
}

namespace {

void read_membership(const brain::ConfigNode& node, const std::filesystem::path& dir, Profile& p) {
  if (node.is_map()) {
    p.membership = brain::read_membership(node);
    p.membership_source = "inline";
    return;
  }
  const std::string name = node.text();
  if (name == "default") return;
  const std::filesystem::path file = dir / name;
  std::string text;
  try {
    text = brain::read_text_file(file, "membership file");
  } catch (const std::runtime_error& e) {
    node.fail(e.what());
  }
  p.membership = brain::parse_membership(text, file.string());
  p.membership_source = file.string();
}

// The profile's `simulator`: the SimpleSoccer configuration, read as a simplesoccer.yaml is (keys
// it lacks keep the defaults), its errors at the rule file's lines; or `none`.
void read_world(const brain::ConfigNode& profile, Profile& p) {
  const brain::ConfigNode node = profile[kWorldKey];
  if (node.yaml().IsNull())  // an empty value has no line of its own (YAML gives the next one's)
    for (const auto& item : profile.yaml())
      if (item.first.Scalar() == kWorldKey)
        throw brain::ConfigError(profile.source() + ":" + std::to_string(item.first.Mark().line + 1) + ":" +
                                 std::to_string(item.first.Mark().column + 1) + ": key '" + kWorldKey +
                                 "' is empty: give the SimpleSoccer configuration (a mapping), or none");
  if (!node.is_map()) {
    if (!node.yaml().IsScalar() || node.text() != "none")
      node.fail("expected the SimpleSoccer configuration the rule set was evolved in (a mapping), or none");
    p.world = World::None;
    return;
  }
  try {
    p.simulator = simplesoccer::read_config(node.yaml(), node.source(), kWorldKey + ".");
  } catch (const simplesoccer::ConfigError& e) {
    throw brain::ConfigError(e.what());
  }
  p.world = World::SimpleSoccer;
}

// The player's keys, required and optional.
std::vector<std::string> player_keys() {
  std::vector<std::string> keys = kKeys;
  keys.insert(keys.end(), kOptionalKeys.begin(), kOptionalKeys.end());
  return keys;
}

}  // namespace

Profile read_profile(const brain::ConfigNode& node, const std::filesystem::path& dir) {
  std::vector<std::string> keys = kKeys;
  keys.push_back(kWorldKey);
  std::vector<std::string> known = player_keys();
  known.push_back(kWorldKey);
  node.only_keys(known);  // the world's key too: a version 1 profile that has one is told below
  if (!node.has("profile")) node.fail("the player profile lacks 'profile' (every key of it is required)");
  const long long version = node["profile"].integer_in(1, 1000);
  if (version > kVersion)
    node["profile"].fail("this is profile version " + node["profile"].text() +
                         "; this program reads versions up to " + std::to_string(kVersion));
  if (version == 1) keys.pop_back();
  if (version == 1 && node.has(kWorldKey))
    node[kWorldKey].fail("a version 1 profile records no simulator: write 'profile: 2' to record it");
  for (const std::string& key : keys)
    if (!node.has(key)) node.fail("the player profile lacks '" + key + "' (every key of it is required)");
  Profile p;
  p.skills = brain::read_skillset(node);
  p.default_action = node["default_action"].word(skills::kDefaultActionWords);
  p.unseen = node["unseen"].word(brain::kUnseenWords);
  p.ties = node["ties"].word(brain::kTieWords);
  p.directional = node["directional"].boolean();
  read_membership(node["membership"], dir, p);
  if (version >= 2) read_world(node, p);
  return p;
}

std::string value_of(const Profile& p, const std::string& key) {
  if (key == "profile") return std::to_string(kVersion);
  if (key == "mode") return p.skills.mode == brain::Mode::Native ? "native" : "emulation";
  if (key == "actions" || key == "visible_premise" || key == "toward_directions") {
    const std::string all = brain::skillset_yaml(p.skills, "");
    const std::size_t at = all.find(key + ": ");
    return all.substr(at + key.size() + 2, all.find('\n', at) - at - key.size() - 2);
  }
  if (key == "default_action") return std::string(skills::kDefaultActionWords.word(p.default_action));
  if (key == "unseen") return std::string(brain::kUnseenWords.word(p.unseen));
  if (key == "ties") return std::string(brain::kTieWords.word(p.ties));
  if (key == "directional") return p.directional ? "true" : "false";
  if (key == "opponent_premise") return p.skills.opponent_premise ? "true" : "false";
  if (key == "membership") return p.membership ? "custom" : "default";
  throw std::invalid_argument("no profile key '" + key + "'");
}

void emit_profile(YAML::Emitter& out, const Profile& p) {
  // In the order of kKeys, then the world; without one the profile stays version 1, as read.
  out << YAML::BeginMap << YAML::Key << "profile" << YAML::Value
      << (p.world == World::Unknown ? 1 : kVersion);
  brain::emit_skillset(out, p.skills);
  for (const char* key : {"default_action", "unseen", "ties"})
    out << YAML::Key << key << YAML::Value << value_of(p, key);
  out << YAML::Key << "directional" << YAML::Value << p.directional;
  out << YAML::Key << "membership" << YAML::Value;
  if (p.membership)
    brain::emit_membership(out, *p.membership);
  else
    out << "default";
  if (p.world != World::Unknown) {
    out << YAML::Key << kWorldKey << YAML::Value;
    if (p.world == World::SimpleSoccer)
      simplesoccer::emit_config(out, p.simulator);
    else
      out << "none";
  }
  out << YAML::EndMap;
}

std::string to_yaml(const Profile& p) {
  YAML::Emitter out;
  emit_profile(out, p);
  return brain::emitted_text(out);
}

std::vector<std::string> differences(const Profile& a, const Profile& b) {
  std::vector<std::string> keys;
  for (const std::string& key : player_keys())
    if (key == "membership" ? a.membership != b.membership : value_of(a, key) != value_of(b, key))
      keys.push_back(key);
  return keys;
}

}  // namespace profile
