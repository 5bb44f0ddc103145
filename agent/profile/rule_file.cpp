#include "profile/rule_file.hpp"

#include <filesystem>

#include "brain/config_reader.hpp"
#include "brain/rule_text.hpp"
#include "brain/text_io.hpp"

namespace profile {
namespace {

bool profile_line(std::string_view line) { return line.substr(0, 2) == "#|"; }
// "#|" after leading blanks: meant as a profile line, but YAML would read it shifted.
bool indented_profile_line(std::string_view line) {
  const std::size_t first = line.find_first_not_of(" \t");
  return first != std::string_view::npos && first > 0 && line.substr(first, 2) == "#|";
}

// Without trailing blanks and carriage returns, which printing would not keep.
std::string_view trimmed(std::string_view line) {
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t'))
    line.remove_suffix(1);
  return line;
}

}  // namespace

RuleFile parse_rule_file(std::string_view text, const std::string& source, const Profile& fallback) {
  RuleFile f;
  // The profile's YAML keeps every line where it was ("#|" becomes two spaces, other lines
  // empty), so the YAML reader's lines and columns are the file's.
  std::string yaml;
  bool in_header = true, in_rules = false, any_yaml = false;
  int line_number = 0, first_profile_line = 0;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string_view line = trimmed(text.substr(at, end - at));
    at = end + 1;
    ++line_number;
    if (indented_profile_line(line))
      throw brain::ParseError(source, line_number, 1,
                              "a player profile line (\"#|\") must start at the line's first column");
    if (profile_line(line)) {
      if (in_rules)
        throw brain::ParseError(source, line_number, 1,
                                "a player profile line (\"#|\") after the first rule: the profile "
                                "belongs at the head of the file");
      if (!f.has_profile) first_profile_line = line_number;
      f.has_profile = true;
      any_yaml = any_yaml || line.find_first_not_of(" \t", 2) != std::string_view::npos;
      in_header = false;
      yaml += "  " + std::string(line.substr(2)) + "\n";
      continue;
    }
    yaml += "\n";
    const std::size_t first = line.find_first_not_of(" \t");
    const bool comment = first != std::string_view::npos && line[first] == '#';
    if (in_header && comment && first == 0)
      f.header.emplace_back(line);
    else
      in_header = false;
    if (first != std::string_view::npos && !comment) in_rules = true;
  }
  if (f.has_profile && !any_yaml)
    throw brain::ParseError(source, first_profile_line, 1,
                            "an empty player profile (\"#|\" lines without YAML)");
  if (f.has_profile) {
    const brain::ConfigNode root = brain::ConfigNode::parse(yaml, source);
    f.profile = read_profile(root, std::filesystem::path(source).parent_path());
  } else {
    f.profile = fallback;
  }
  f.rules = brain::parse_rules(text, source, f.profile.skills);
  return f;
}

RuleFile load_rule_file(const std::string& path, const Profile& fallback) {
  return parse_rule_file(brain::read_text_file(path, "rule set file", brain::kMaxRuleFileBytes), path,
                         fallback);
}

std::string to_text(const RuleFile& file) {
  std::string out;
  for (const std::string& line : file.header) out += line + "\n";
  if (file.has_profile) {
    const std::string yaml = to_yaml(file.profile);
    for (std::size_t at = 0; at < yaml.size();) {
      const std::size_t end = yaml.find('\n', at);
      out += "#| " + yaml.substr(at, end - at) + "\n";
      at = end + 1;
    }
  }
  if (!out.empty()) out += "\n";
  return out + brain::to_text(file.rules);
}

std::vector<std::string> header_text(const RuleFile& file) {
  std::vector<std::string> lines;
  for (const std::string& line : file.header) {
    const std::size_t start = line.find_first_not_of("# ");
    if (start != std::string::npos) lines.push_back(line.substr(start));
  }
  return lines;
}

}  // namespace profile
