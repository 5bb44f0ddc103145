// What the build knows of its release (release_info.cpp is written by CMake at every build).
#pragma once

#include <string_view>

namespace release {
extern const std::string_view kVersion;    // the project's version in CMake
extern const std::string_view kBinToData;  // from the installed bin/ to the installed data
std::string_view commit();                 // the git commit built, "unknown" outside a clone
}  // namespace release
