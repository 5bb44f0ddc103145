// libFuzzer target: the rule reader must survive any file, and whatever it accepts must print
// and read back as the same rule set. Build and run: tools/fuzz fuzz_rules SECONDS.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "brain/rule_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  brain::RuleSet rules;
  try {
    rules = brain::parse_rules(text, "fuzz.rules");
  } catch (const brain::ParseError&) {
    return 0;  // a located error is the right answer to a bad file
  }
  if (brain::parse_rules(brain::to_text(rules), "printed.rules") != rules) std::abort();
  return 0;
}
