// libFuzzer target: the game log reader must survive any file (a log or a located error), and
// the page must be written for whatever it reads.
// Build and run: tools/fuzz fuzz_rcg SECONDS.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "view/page.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const view::GameLog log =
        view::parse_rcg(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.rcg");
    const std::string page = view::game_page(log, {}, "fuzz");
    if (page.find("</script><script>alert") != std::string::npos) std::abort();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
