/// @file
/// The sensors' Gaussian noise (docs/model.md §17.2, eq. 17.3): a counter-based SplitMix64 and
/// Box–Muller, so that the value for (seed, cycle, channel) is the same on any thread, rank or
/// machine, and can be recomputed by anyone from the formula.
#pragma once

#include <cmath>
#include <cstdint>

namespace sgfpt {

/// z_i, the i-th output (0-based) of SplitMix64 seeded with S: state_i = S + (i + 1)·γ.
inline std::uint64_t splitmix64_output(std::uint64_t seed, std::uint64_t i) {
  std::uint64_t z = seed + (i + 1) * 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// u = ((z >> 11) + 0.5) · 2⁻⁵³, in (0, 1).
inline double open_unit_interval(std::uint64_t z) {
  return (static_cast<double>(z >> 11) + 0.5) * 0x1.0p-53;
}

/// ν of cycle k, channel c (0 … 3n − 1) for n joints (eq. 17.3): Box–Muller, cosine branch, on
/// the outputs i = (k·3n + c)·2 and i + 1.
inline double sensor_noise(std::uint64_t seed, long k, int channel, int n) {
  const std::uint64_t i =
      (static_cast<std::uint64_t>(k) * static_cast<std::uint64_t>(3 * n) +
       static_cast<std::uint64_t>(channel)) * 2;
  const double u0 = open_unit_interval(splitmix64_output(seed, i));
  const double u1 = open_unit_interval(splitmix64_output(seed, i + 1));
  return std::sqrt(-2.0 * std::log(u0)) * std::cos(6.283185307179586 * u1);
}

}  // namespace sgfpt
