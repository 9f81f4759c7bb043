#pragma once
// Random numbers that are the same with every standard library: mt19937_64's
// output is fixed by the standard, the mappings below are ours (the standard
// distributions are implementation-defined).

#include <cmath>
#include <cstdint>
#include <random>

namespace carry::obstacles {

using Rng = std::mt19937_64;

/// Uniform in [0, 1).
inline double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
inline double uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }
/// Standard normal (Box-Muller).
inline double normal(Rng& rng) {
  const double u1 = 1.0 - uniform01(rng), u2 = uniform01(rng);  // u1 in (0, 1]
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}
/// A seed of its own for stream `k` of `seed` (robots' sensors, generators, ...).
inline std::uint64_t substream(std::uint64_t seed, std::uint64_t k) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (k + 1);  // splitmix64
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace carry::obstacles
