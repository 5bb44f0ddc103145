// Reading validated YAML: every error names the source, the key path and its line and column.
// Writing it: every writer builds its document with yaml-cpp's emitter, which quotes what needs
// quoting (a path with spaces, a colon, a '#', quotes or a leading '-'), never by hand.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "brain/word_table.hpp"

namespace brain {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The whole of a configuration file; a ConfigError "PATH: cannot open WHAT" when it cannot be read.
std::string read_config_text(const std::string& path, std::string_view what);

// The emitter's document as text that ends in a newline, each line led by `indent` (for YAML
// inside another file, e.g. a rule file's profile). Throws std::logic_error when the emitter
// refused what it was given (an unbalanced map, a key without a value).
std::string emitted_text(const YAML::Emitter& out, const std::string& indent = "");

// The shortest text that reads back as the same double: how numbers go to the emitter, whose
// own doubles print 17 digits (0.1 as 0.10000000000000001).
std::string shortest_number(double value);

// A YAML node with the way it was reached, so that errors can say where.
class ConfigNode {
 public:
  // Parses `text`; a syntax error becomes a ConfigError naming `source`.
  static ConfigNode parse(std::string_view text, const std::string& source);

  [[noreturn]] void fail(const std::string& message) const;

  bool has(const std::string& key) const;
  ConfigNode operator[](const std::string& key) const;  // the key must exist
  std::vector<std::string> keys() const;                // of a map, in file order
  // Rejects keys not in `allowed`, so that typos do not pass silently.
  void only_keys(const std::vector<std::string>& allowed) const;

  std::size_t size() const;                // of a sequence
  ConfigNode at(std::size_t index) const;  // of a sequence
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_map() const { return node_.IsMap(); }

  double number() const;
  double number_in(double lo, double hi) const;
  long long integer_in(long long lo, long long hi) const;
  bool boolean() const;
  std::string text() const;
  // One of the words of `words`, or an error listing them.
  template <typename E, std::size_t N>
  E word(const WordTable<E, N>& words) const {
    const std::string w = text();
    if (const auto value = words.parse(w)) return *value;
    fail("expected one of " + words.list() + ", got '" + w + "'");
  }
  const std::string& path() const { return path_; }
  // The node and its source, for a reader of its own (SimpleSoccer's, for a profile's simulator).
  const YAML::Node& yaml() const { return node_; }
  const std::string& source() const { return source_; }

 private:
  ConfigNode(YAML::Node node, std::string source, std::string path)
      : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {}
  std::string where() const;

  YAML::Node node_;
  std::string source_;
  std::string path_;
};

}  // namespace brain
