#pragma once
// The project's only source of randomness: xoshiro256** seeded through SplitMix64,
// with its own uniform and normal draws, so the same seed gives the same numbers on
// every platform and standard library (std:: distributions are implementation-defined).
// An Rng is a value: copy it to fork a stream; never share one between threads.
#include <array>
#include <cstdint>
#include <string_view>

#include "core/numerics.hpp"

namespace swarmbench {

class Rng {
 public:
  // `numerics` chooses normal()'s sampler (core/numerics.hpp); the uniforms are the same.
  explicit Rng(std::uint64_t seed, Numerics numerics = default_numerics);

  // Inline: the optimizers draw millions per step, and a call across the shared library
  // costs about as much as the draw.
  std::uint64_t next_u64() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17U;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11U) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Standard normal: numerics v2, the ziggurat (Boost.Random's, 128 layers, one draw of
  // the engine for about 99% of values); v1, Box–Muller (both values of a pair used).
  double normal();
  Numerics numerics() const { return numerics_; }
  // Uniform integer in [0, n), n > 0, without modulo bias.
  std::uint64_t below(std::uint64_t n);

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  double box_muller();

  std::array<std::uint64_t, 4> s_{};
  Numerics numerics_ = default_numerics;
  double spare_normal_ = 0.0;
  bool has_spare_ = false;
};

// Seed derivation (protocol §8): seeds are pure functions of their inputs.
std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b);
std::uint64_t hash_name(std::string_view name);  // FNV-1a 64
std::uint64_t world_seed(std::uint64_t master, std::uint64_t problem, std::uint64_t run);
std::uint64_t optimizer_seed(std::uint64_t master, std::uint64_t problem, std::uint64_t run,
                             std::string_view algorithm);

}  // namespace swarmbench
