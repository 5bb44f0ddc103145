#include "brain/config_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <unordered_set>

#include "brain/text_io.hpp"

namespace brain {

std::string read_config_text(const std::string& path, std::string_view what) {
  try {
    return read_text_file(path, what);
  } catch (const std::runtime_error& err) {
    throw ConfigError(err.what());
  }
}

std::string emitted_text(const YAML::Emitter& out, const std::string& indent) {
  if (!out.good()) throw std::logic_error("YAML emitter: " + out.GetLastError());
  const std::string_view text(out.c_str(), out.size());
  std::string s;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    s.append(indent).append(text.substr(at, end - at)).push_back('\n');
    at = end + 1;
  }
  return s;
}

std::string shortest_number(double value) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr);
}

namespace {

// yaml-cpp keeps both entries of a repeated key and reads the first: a setting written twice
// would silently lose its second value, so it is an error. The walk needs no recursion, and it
// visits at most one node per byte of text: aliases revisit nodes (an anchor may even contain
// itself, `a: &x [*x]`, or nest "billion laughs"), and past that bound the file is refused.
void reject_duplicate_keys(const YAML::Node& root, const std::string& source, std::size_t text_size) {
  std::vector<YAML::Node> pending{root};
  std::size_t visits = 0;
  while (!pending.empty()) {
    if (++visits > text_size + 16)
      throw ConfigError(source +
                        ": aliases repeat more of the file than it holds (a recursive or exploding alias)");
    const YAML::Node node = pending.back();
    pending.pop_back();
    if (node.IsMap()) {
      std::unordered_set<std::string> seen;
      for (const auto& item : node) {
        pending.push_back(item.second);
        if (!item.first.IsScalar()) continue;  // settings have plain keys; others fail as unknown keys
        const std::string& key = item.first.Scalar();
        if (!seen.insert(key).second) {
          const YAML::Mark m = item.first.Mark();
          throw ConfigError(source + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) +
                            ": key '" + printable(key, 60) + "' appears twice in one mapping");
        }
      }
    } else if (node.IsSequence()) {
      for (const auto& item : node) pending.push_back(item);
    }
  }
}

}  // namespace

ConfigNode ConfigNode::parse(std::string_view text, const std::string& source) {
  try {
    YAML::Node root = YAML::Load(std::string(text));
    if (!root.IsMap()) {
      const YAML::Mark m = root.Mark();
      throw ConfigError(
          source +
          (m.is_null() ? "" : ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1)) +
          ": expected a YAML mapping at the top level");
    }
    reject_duplicate_keys(root, source, text.size());
    return ConfigNode(root, source, "");
  } catch (const YAML::Exception& e) {
    std::ostringstream out;
    out << source << ':' << e.mark.line + 1 << ':' << e.mark.column + 1 << ": " << e.msg;
    throw ConfigError(out.str());
  }
}

std::string ConfigNode::where() const {
  std::ostringstream out;
  out << source_;
  const YAML::Mark mark = node_.Mark();
  if (!mark.is_null()) out << ':' << mark.line + 1 << ':' << mark.column + 1;
  if (!path_.empty()) out << ": key '" << path_ << "'";
  return out.str();
}

void ConfigNode::fail(const std::string& message) const {
  throw ConfigError(where() + ": " + printable(message, 400));
}

bool ConfigNode::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

ConfigNode ConfigNode::operator[](const std::string& key) const {
  if (!node_.IsMap()) fail("expected a mapping");
  const std::string child = path_.empty() ? key : path_ + "." + key;
  YAML::Node value = node_[key];
  if (!value.IsDefined()) fail("missing key '" + child + "'");
  return ConfigNode(value, source_, child);
}

std::vector<std::string> ConfigNode::keys() const {
  if (!node_.IsMap()) fail("expected a mapping");
  std::vector<std::string> out;
  for (const auto& item : node_) {
    if (!item.first.IsScalar())
      ConfigNode(item.first, source_, path_).fail("a key that is not a plain word (a list or a mapping)");
    out.push_back(item.first.Scalar());
  }
  return out;
}

void ConfigNode::only_keys(const std::vector<std::string>& allowed) const {
  for (const std::string& key : keys()) {
    bool known = false;
    for (const std::string& a : allowed) known = known || a == key;
    if (!known) (*this)[key].fail("unknown key");
  }
}

std::size_t ConfigNode::size() const {
  if (!node_.IsSequence()) fail("expected a list");
  return node_.size();
}

ConfigNode ConfigNode::at(std::size_t index) const {
  if (!node_.IsSequence() || index >= node_.size())
    fail("expected a list with an element " + std::to_string(index));
  return ConfigNode(node_[index], source_, path_ + "[" + std::to_string(index) + "]");
}

double ConfigNode::number() const {
  if (!node_.IsScalar()) fail("expected a number");
  std::string s = node_.Scalar();
  std::istringstream in(s);
  double v = 0;
  in >> v;
  if (in.fail() || !in.eof() || !std::isfinite(v)) fail("expected a number, got '" + s + "'");
  return v;
}

double ConfigNode::number_in(double lo, double hi) const {
  const double v = number();
  if (v < lo || v > hi) {
    std::ostringstream out;
    out << "value " << v << " is outside [" << lo << ", " << hi << "]";
    fail(out.str());
  }
  return v;
}

long long ConfigNode::integer_in(long long lo, long long hi) const {
  const double v = number();
  if (v != std::floor(v)) fail("expected a whole number, got '" + node_.Scalar() + "'");
  if (v < static_cast<double>(lo) || v > static_cast<double>(hi))
    fail("value " + node_.Scalar() + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<long long>(v);
}

bool ConfigNode::boolean() const {
  if (node_.IsScalar()) {
    const std::string s = node_.Scalar();
    if (s == "true" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "no" || s == "off") return false;
  }
  fail("expected true or false");
}

std::string ConfigNode::text() const {
  if (!node_.IsScalar()) fail("expected a word or text");
  return node_.Scalar();
}

}  // namespace brain
