// libFuzzer target: experiment YAML must give a located error or an experiment, never a crash
// or a hang. Build and run: tools/fuzz fuzz_experiment SECONDS.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "experiment/experiment.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    // Relative files (base, membership, simulator, options) are looked for in a folder that
    // does not exist; absolute ones must be regular files (devices are refused).
    const experiment::Experiment e =
        experiment::parse_experiment(text, "fuzz-missing-folder/experiment.yaml");
    volatile std::size_t sink = experiment::to_yaml(e, "m.yaml", "s.yaml").size();
    (void)sink;
  } catch (const std::exception&) {
  }
  return 0;
}
