// Seeded randomness that gives the same numbers on every platform: std::mt19937_64 is fully
// specified by the standard, but std::uniform_*_distribution is not, so draw through these.
#pragma once

#include <cstdint>
#include <random>

namespace ga {

using Rng = std::mt19937_64;

// Uniform in [0, n), n > 0, without modulo bias (rejection sampling).
inline std::uint64_t uniform_below(Rng& rng, std::uint64_t n) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t x;
  do x = rng();
  while (x >= limit);
  return x % n;
}

inline int uniform_int(Rng& rng, int lo, int hi) {  // inclusive
  return lo + static_cast<int>(uniform_below(rng, static_cast<std::uint64_t>(hi - lo) + 1));
}

inline double uniform01(Rng& rng) {  // [0, 1), 53 random bits
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

inline bool chance(Rng& rng, double p) { return uniform01(rng) < p; }

// Mixes several numbers into one well-spread 64-bit seed (splitmix64 steps).
inline std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b, std::uint64_t c = 0, std::uint64_t d = 0) {
  std::uint64_t h = 0x9E3779B97F4A7C15ull;
  for (std::uint64_t v : {a, b, c, d}) {
    h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h ^= h >> 30;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 27;
    h *= 0x94D049BB133111EBull;
    h ^= h >> 31;
  }
  return h;
}

}  // namespace ga
