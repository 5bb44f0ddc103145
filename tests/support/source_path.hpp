// Test data lives in the source tree: FS_SOURCE_DIR is the repository's root, set by CMake.
#pragma once

#include <string>
#include <string_view>

namespace test_support {

// A file of the repository, from its path relative to the root ("rulesets/x.rules").
inline std::string source_path(std::string_view relative) {
  return std::string(FS_SOURCE_DIR) + "/" + std::string(relative);
}

}  // namespace test_support
