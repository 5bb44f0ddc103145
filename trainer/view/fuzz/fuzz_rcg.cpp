// libFuzzer target: the game log reader must survive any file: a log or a located error.
// Build and run: tools/fuzz fuzz_rcg SECONDS.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "view/rcg.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    view::parse_rcg(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.rcg");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
