// The real rcssserver of the live tests: the binary $RCSSSERVER names (and for the tests against
// helios-base, its folder $HELIOS names). Without it a live test skips with a message, except
// under CI=true, where CI builds the server and helios-base (.ci/run) and a skip would hide a
// failure: there it fails.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "brain/text_io.hpp"
#include "rcss/server.hpp"
#include "support/source_path.hpp"

namespace test_support {

inline std::optional<std::string> live_server() {
  const char* b = std::getenv("RCSSSERVER");
  if (!b || !*b) return std::nullopt;
  return rcss::server_binary(b);  // throws, naming it, when it is not an executable
}

inline bool under_ci() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

// helios-base's folder, as tools/build-helios prints it: the folder $HELIOS names.
inline std::optional<std::string> live_helios() {
  const char* h = std::getenv("HELIOS");
  if (!h || !*h) return std::nullopt;
  return std::string(h);
}

// server-configs/training.options, as the trainer's pitches use it.
inline std::vector<std::string> training_options() {
  const std::string file = "server-configs/training.options";
  return rcss::parse_options(brain::read_text_file(source_path(file), "server options"), file);
}

}  // namespace test_support

// Declares `const std::string binary` (the server), or skips the test (fails it under CI).
#define FS_REQUIRE_LIVE_SERVER(binary)                                                              \
  const std::optional<std::string> binary##_or = test_support::live_server();                       \
  if (!binary##_or) {                                                                               \
    if (test_support::under_ci()) FAIL() << "CI=true but RCSSSERVER is not set: .ci/run builds it"; \
    GTEST_SKIP() << "set RCSSSERVER to an rcssserver binary to run the live tests";                 \
  }                                                                                                 \
  const std::string binary = *binary##_or

// Declares `const std::string dir` (helios-base's folder), or skips the test (fails it under CI,
// where .ci/run builds helios-base too).
#define FS_REQUIRE_HELIOS(dir)                                                                       \
  const std::optional<std::string> dir##_or = test_support::live_helios();                           \
  if (!dir##_or) {                                                                                   \
    if (test_support::under_ci()) FAIL() << "CI=true but HELIOS is not set: .ci/run builds it";      \
    GTEST_SKIP() << "set HELIOS to helios-base's folder (tools/build-helios) to run the live tests " \
                    "against helios-base";                                                           \
  }                                                                                                  \
  const std::string dir = *dir##_or
