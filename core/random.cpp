#include "core/random.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <boost/random/normal_distribution.hpp>

namespace swarmbench {
namespace {

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31U);
}

}  // namespace

Rng::Rng(std::uint64_t seed, Numerics numerics) : numerics_(numerics) {
  std::uint64_t state = seed;
  for (auto& word : s_) word = splitmix64(state);
}

namespace {

// The engine as Boost.Random's distributions take one.
struct BoostEngine {
  using result_type = std::uint64_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
  result_type operator()() { return rng->next_u64(); }
  Rng* rng;
};

}  // namespace

double Rng::normal() {
  if (numerics_ == Numerics::v1) return box_muller();
  BoostEngine engine{this};
  return boost::random::normal_distribution<double>()(engine);
}

double Rng::box_muller() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_normal_;
  }
  const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
  const double u2 = uniform();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * std::numbers::pi * u2;
  spare_normal_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

std::uint64_t Rng::below(std::uint64_t n) {
  // Rejection of the top partial block keeps every value equally likely.
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
  std::uint64_t x = next_u64();
  while (x >= limit) x = next_u64();
  return x % n;
}

std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b) {
  std::uint64_t state = a ^ (b + 0x9E3779B97F4A7C15ULL + (a << 6U) + (a >> 2U));
  return splitmix64(state);
}

std::uint64_t hash_name(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::uint64_t world_seed(std::uint64_t master, std::uint64_t problem, std::uint64_t run) {
  return mix_seed(mix_seed(mix_seed(master, 0x776f726c64ULL /* "world" */), problem), run);
}

std::uint64_t optimizer_seed(std::uint64_t master, std::uint64_t problem, std::uint64_t run,
                             std::string_view algorithm) {
  return mix_seed(world_seed(master, problem, run), hash_name(algorithm));
}

}  // namespace swarmbench
