#pragma once
// The one RNG type: owned by a run, seeded from its request. Its uniform draws
// are computed from raw 64-bit output, so they are the same with any standard library.
#include <cstdint>
#include <random>

namespace parkstack::core {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1).
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  /// Standard normal (Box-Muller on our own uniforms, for the same reason).
  double normal();
  std::uint64_t next() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace parkstack::core
