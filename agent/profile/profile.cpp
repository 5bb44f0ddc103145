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

}  // namespace

Profile read_profile(const brain::ConfigNode& node, const std::filesystem::path& dir) {
  node.only_keys(kKeys);
  for (const std::string& key : kKeys)
    if (!node.has(key)) node.fail("the player profile lacks '" + key + "' (every key of it is required)");
  if (node["profile"].integer_in(1, 1000) != kVersion)
    node["profile"].fail("this is profile version " + node["profile"].text() +
                         "; this program reads version " + std::to_string(kVersion));
  Profile p;
  p.skills = brain::read_skillset(node);
  p.default_action = node["default_action"].word(skills::kDefaultActionWords);
  p.unseen = node["unseen"].word(brain::kUnseenWords);
  p.ties = node["ties"].word(brain::kTieWords);
  p.directional = node["directional"].boolean();
  read_membership(node["membership"], dir, p);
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
  if (key == "membership") return p.membership ? "custom" : "default";
  throw std::invalid_argument("no profile key '" + key + "'");
}

void emit_profile(YAML::Emitter& out, const Profile& p) {
  // In the order of kKeys.
  out << YAML::BeginMap << YAML::Key << "profile" << YAML::Value << kVersion;
  brain::emit_skillset(out, p.skills);
  for (const char* key : {"default_action", "unseen", "ties"})
    out << YAML::Key << key << YAML::Value << value_of(p, key);
  out << YAML::Key << "directional" << YAML::Value << p.directional;
  out << YAML::Key << "membership" << YAML::Value;
  if (p.membership)
    brain::emit_membership(out, *p.membership);
  else
    out << "default";
  out << YAML::EndMap;
}

std::string to_yaml(const Profile& p) {
  YAML::Emitter out;
  emit_profile(out, p);
  return brain::emitted_text(out);
}

std::vector<std::string> differences(const Profile& a, const Profile& b) {
  std::vector<std::string> keys;
  for (const std::string& key : kKeys)
    if (key == "membership" ? a.membership != b.membership : value_of(a, key) != value_of(b, key))
      keys.push_back(key);
  return keys;
}

}  // namespace profile
