#pragma once
// Portable random helpers: std::uniform_*_distribution differ between standard libraries, so these
// give the same numbers everywhere for the same std::mt19937_64 seed.
#include <cstdint>
#include <random>

namespace simplesoccer {

using Rng = std::mt19937_64;

// Uniform integer in [lo, hi] (inclusive) by rejection, so there is no modulo bias.
inline int uniform_int(Rng& rng, int lo, int hi) {
  const std::uint64_t span = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo) + 1U;
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % span;
  std::uint64_t r = rng();
  while (r >= limit) r = rng();
  return static_cast<int>(static_cast<std::int64_t>(lo) + static_cast<std::int64_t>(r % span));
}

// Uniform real in [0, 1) from the top 53 bits.
inline double uniform_unit(Rng& rng) { return static_cast<double>(rng() >> 11U) * 0x1.0p-53; }

}  // namespace simplesoccer
