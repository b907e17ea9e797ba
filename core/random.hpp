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

  std::uint64_t next_u64();
  // Uniform in [0, 1) with 53 random bits.
  double uniform();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi);
  // Standard normal: numerics v2, the ziggurat (Boost.Random's, 128 layers, one draw of
  // the engine for about 99% of values); v1, Box–Muller (both values of a pair used).
  double normal();
  Numerics numerics() const { return numerics_; }
  // Uniform integer in [0, n), n > 0, without modulo bias.
  std::uint64_t below(std::uint64_t n);

 private:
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
