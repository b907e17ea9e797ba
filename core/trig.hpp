#pragma once
// Headings turned into unit vectors, as F, the screen and the world's moves need them
// (core/numerics.hpp says which arithmetic each version uses).
//   v1: libm's cos and sin, one angle at a time (correctly rounded in practice, glibc).
//   v2: SLEEF's deterministic vectorized sincos (Sleef_cinz_sincosd2_u35sse2), two angles at
//       a time, each value within 3.5 ulp of the exact one (SLEEF's bound); the same bits on every
//       x86-64 machine whatever its vector extensions, and from either lane.
// Either way a position p + v (cos, sin) is a pure function of (p, heading, v).
#include <cstddef>

#include "core/geometry.hpp"
#include "core/numerics.hpp"

namespace swarmbench {

// cos_out[k], sin_out[k] of angle[k] for k < n.
void sincos_n(const double* angle, std::size_t n, double* cos_out, double* sin_out, Numerics numerics);

// p + speed (cos heading, sin heading), by `numerics`' sine and cosine.
Vec2 step_along(const Vec2& p, double heading, double speed, Numerics numerics);

}  // namespace swarmbench
