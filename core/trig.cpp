#include "core/trig.hpp"

#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <sleef.h>

namespace swarmbench {
namespace {

// Two angles at once, SLEEF's deterministic (no FMA) 3.5-ulp code: its SSE2 build (every
// x86-64 has it), elsewhere the same code in plain C.
void sleef_pair(const double* angle, double* c, double* s) {
#if defined(__SSE2__)
  const Sleef___m128d_2 r = Sleef_cinz_sincosd2_u35sse2(_mm_loadu_pd(angle));
  _mm_storeu_pd(s, r.x);
  _mm_storeu_pd(c, r.y);
#else
  for (int k = 0; k < 2; ++k) {
    const Sleef_double_2 r = Sleef_cinz_sincosd1_u35purec(angle[k]);
    s[k] = r.x;
    c[k] = r.y;
  }
#endif
}

}  // namespace

void sincos_n(const double* angle, std::size_t n, double* cos_out, double* sin_out, Numerics numerics) {
  if (numerics == Numerics::v1) {
    for (std::size_t k = 0; k < n; ++k) {
      cos_out[k] = std::cos(angle[k]);
      sin_out[k] = std::sin(angle[k]);
    }
    return;
  }
  std::size_t k = 0;
  for (; k + 2 <= n; k += 2) sleef_pair(angle + k, cos_out + k, sin_out + k);
  if (k < n) {
    const double pair[2] = {angle[k], angle[k]};
    double c[2];
    double s[2];
    sleef_pair(pair, c, s);
    cos_out[k] = c[0];
    sin_out[k] = s[0];
  }
}

Vec2 step_along(const Vec2& p, double heading, double speed, Numerics numerics) {
  if (numerics == Numerics::v1) return step_along(p, heading, speed);
  double c = 0.0;
  double s = 0.0;
  sincos_n(&heading, 1, &c, &s, numerics);
  return p + speed * Vec2(c, s);
}

}  // namespace swarmbench
