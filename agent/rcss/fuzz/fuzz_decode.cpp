// libFuzzer target: the s-expression reader and every decoder must survive any datagram.
// Build: CXX=clang++ cmake -S . -B build/fuzz -G Ninja -DFS_FUZZ=ON && cmake --build build/fuzz --target
// fuzz_rcss Run:   build/fuzz/agent/fuzz_rcss -max_len=8192 tests/rcss/fixtures/corpus (any seed folder)
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "rcss/messages.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static rcss::Decoder decoder;
  const rcss::Message& m = decoder.decode(std::string_view(reinterpret_cast<const char*>(data), size));
  volatile std::size_t sink = m.objects.size() + m.params.size() + m.head.size();
  (void)sink;
  return 0;
}
