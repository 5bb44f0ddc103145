// libFuzzer target: the rule file reader (player profile and rules) must survive any file, and
// whatever it accepts must print and read back as the same file. Build and run:
// tools/fuzz fuzz_rules SECONDS.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "profile/rule_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  profile::RuleFile file;
  try {
    file = profile::parse_rule_file(text, "fuzz/fuzz.rules");
  } catch (const std::runtime_error&) {
    return 0;  // a located error (ParseError, ConfigError) is the right answer to a bad file
  }
  const std::string printed = profile::to_text(file);
  const profile::RuleFile back = profile::parse_rule_file(printed, "fuzz/printed.rules");
  if (back.rules != file.rules || back.has_profile != file.has_profile || back.profile != file.profile ||
      back.header != file.header || profile::to_text(back) != printed)
    std::abort();
  return 0;
}
