// libFuzzer target: the checkpoint reader must survive any file (a GA state or a located error),
// and what it accepts must save and load back the same. The input is a checkpoint's body: this
// target signs it (FNV-1a, as a forger could), so the fuzzer explores past the checksum.
// Build and run: tools/fuzz fuzz_checkpoint SECONDS (the corpus is a small run's checkpoint).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

#include "ga/evolution.hpp"

namespace {
std::string signed_text(const std::string& body) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : body) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return body + "checksum " + std::to_string(h) + "\n";
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ga::GaConfig config;  // the corpus's run: tools/fuzz evolves 4 rule sets for 3 generations
  config.population = 4;
  config.generations = 3;
  const brain::SkillSet skills = brain::SkillSet::chapter4();
  std::istringstream in(signed_text(std::string(reinterpret_cast<const char*>(data), size)));
  try {
    const ga::Evolution e = ga::Evolution::load(in, config, skills, "fuzz");
    std::ostringstream once, twice;
    e.save(once);
    std::istringstream back(once.str());
    ga::Evolution::load(back, config, skills, "saved").save(twice);
    if (once.str() != twice.str()) std::abort();  // what it reads, it writes back the same
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
