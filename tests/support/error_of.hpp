// The message a call throws, or "" when it returns: for tests of error texts.
#pragma once

#include <exception>
#include <string>

namespace test_support {

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace test_support
