#pragma once
// core/geometry's segment-to-box distance as first written (a root per candidate pair),
// kept so the reference F costs what it cost, and as what the core's must equal bit
// for bit (tests/test_geometry.cpp).
#include "core/geometry.hpp"

namespace swarmbench::reference {

double segment_box_distance(const Vec2& a, const Vec2& b, const Box& box);

}  // namespace swarmbench::reference
