#pragma once
// Which arithmetic the core's random draws and F's positions use (protocol §8).
//
// Numerics are versioned, like the world's rules, because a faster sampler or a
// vectorized sine changes the last bits of every result; an experiment names the
// version it ran with, so a database stays replayable by the build that reads it.
//   v1: Box–Muller normal draws; positions by libm's sincos, one robot at a time
//       (everything stored before 2026-12-22; a spec asks for it with numerics = 1).
//   v2: Boost.Random's ziggurat normal on the same engine; positions by SLEEF's
//       vectorized sincos (Sleef_cinz_sincosd2_u35sse2, within 3.5 ulp), two robots at a time.
// Both are deterministic: the same seed gives the same bits on every run and thread
// count; v2 pins SLEEF's SSE2 code path on x86-64, so the bits do not depend on which
// vector extensions a machine has.
namespace swarmbench {

enum class Numerics : int { v1 = 1, v2 = 2 };

inline constexpr Numerics default_numerics = Numerics::v2;
inline constexpr int numerics_min = 1;
inline constexpr int numerics_max = 2;

}  // namespace swarmbench
