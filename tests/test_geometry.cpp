#include "core/geometry.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/random.hpp"
#include "tests/reference/reference_geometry.hpp"

namespace swarmbench {
namespace {

const Box unit_box{Vec2(0, 0), Vec2(10, 10)};

TEST(Geometry, SquareBoxFromCentreAndSide) {
  const Box b = Box::square(Vec2(5, 7), 4);
  EXPECT_EQ(b.lo, Vec2(3, 5));
  EXPECT_EQ(b.hi, Vec2(7, 9));
  EXPECT_EQ(b.center(), Vec2(5, 7));
  EXPECT_EQ(b.inflated(1).lo, Vec2(2, 4));
}

TEST(Geometry, PointBoxDistance) {
  EXPECT_DOUBLE_EQ(point_box_distance(Vec2(5, 5), unit_box), 0.0);
  EXPECT_DOUBLE_EQ(point_box_distance(Vec2(13, 5), unit_box), 3.0);
  EXPECT_DOUBLE_EQ(point_box_distance(Vec2(13, 14), unit_box), 5.0);  // corner: 3-4-5
  EXPECT_DOUBLE_EQ(signed_point_box_distance(Vec2(2, 5), unit_box), -2.0);
  EXPECT_DOUBLE_EQ(signed_point_box_distance(Vec2(13, 14), unit_box), 5.0);
}

TEST(Geometry, PointSegmentDistance) {
  EXPECT_DOUBLE_EQ(point_segment_distance(Vec2(5, 3), Vec2(0, 0), Vec2(10, 0)), 3.0);
  EXPECT_DOUBLE_EQ(point_segment_distance(Vec2(-3, 4), Vec2(0, 0), Vec2(10, 0)), 5.0);
  EXPECT_DOUBLE_EQ(point_segment_distance(Vec2(3, 4), Vec2(0, 0), Vec2(0, 0)), 5.0);
}

TEST(Geometry, SegmentCrossingBoxHasDistanceZero) {
  EXPECT_TRUE(segment_intersects_box(Vec2(-5, 5), Vec2(15, 5), unit_box));
  EXPECT_DOUBLE_EQ(segment_box_distance(Vec2(-5, 5), Vec2(15, 5), unit_box), 0.0);
  EXPECT_TRUE(segment_intersects_box(Vec2(5, 5), Vec2(6, 6), unit_box));  // inside
  EXPECT_TRUE(segment_intersects_box(Vec2(-5, -5), Vec2(15, 15), unit_box));  // diagonal
}

TEST(Geometry, SegmentMissingBox) {
  // Parallel to a face, 2 above it.
  EXPECT_FALSE(segment_intersects_box(Vec2(-5, 12), Vec2(15, 12), unit_box));
  EXPECT_DOUBLE_EQ(segment_box_distance(Vec2(-5, 12), Vec2(15, 12), unit_box), 2.0);
  // Stops 3 short of the left face.
  EXPECT_DOUBLE_EQ(segment_box_distance(Vec2(-10, 5), Vec2(-3, 5), unit_box), 3.0);
  // Passes the corner (10, 10) diagonally: the line x + y = 24 is 4/sqrt(2) from it.
  EXPECT_NEAR(segment_box_distance(Vec2(24, 0), Vec2(0, 24), unit_box), 4.0 / std::sqrt(2.0),
              1e-12);
}

TEST(Geometry, LeastSignedDistanceAlongASegment) {
  EXPECT_DOUBLE_EQ(min_signed_segment_box_distance(Vec2(-5, 5), Vec2(15, 5), unit_box), -5.0);  // through the centre
  EXPECT_DOUBLE_EQ(min_signed_segment_box_distance(Vec2(-5, -5), Vec2(15, 15), unit_box), -5.0);
  EXPECT_DOUBLE_EQ(min_signed_segment_box_distance(Vec2(2, 5), Vec2(3, 5), unit_box), -3.0);  // inside, deeper
  EXPECT_DOUBLE_EQ(min_signed_segment_box_distance(Vec2(-5, 1), Vec2(15, 1), unit_box), -1.0);  // along a face
  EXPECT_DOUBLE_EQ(min_signed_segment_box_distance(Vec2(-5, 12), Vec2(15, 12), unit_box), 2.0);  // misses
}

TEST(Geometry, SlopeOfTheSignedDistance) {
  EXPECT_LT(signed_distance_slope(Vec2(13, 5), unit_box, Vec2(-1, 0)), 0.0);  // towards the face
  EXPECT_EQ(signed_distance_slope(Vec2(13, 5), unit_box, Vec2(0, 1)), 0.0);   // along it
  EXPECT_GT(signed_distance_slope(Vec2(13, 14), unit_box, Vec2(1, 0)), 0.0);  // off a corner
  EXPECT_LT(signed_distance_slope(Vec2(2, 5), unit_box, Vec2(1, 0)), 0.0);    // inside, towards the centre
  EXPECT_GT(signed_distance_slope(Vec2(2, 5), unit_box, Vec2(-1, 0)), 0.0);   // out the near face
  EXPECT_GT(signed_distance_slope(Vec2(5, 5), unit_box, Vec2(0, 1)), 0.0);    // from the centre, any way is out
  EXPECT_LT(signed_distance_slope(Vec2(10, 10), unit_box, Vec2(-1, -1)), 0.0);  // on the corner, inwards
  EXPECT_GT(signed_distance_slope(Vec2(10, 10), unit_box, Vec2(1, -1)), 0.0);   // on the corner, along out
}

TEST(Geometry, SegmentDiscDistance) {
  const Disc d{Vec2(5, 5), 2};
  EXPECT_DOUBLE_EQ(segment_disc_distance(Vec2(0, 0), Vec2(10, 0), d), 3.0);
  EXPECT_DOUBLE_EQ(segment_disc_distance(Vec2(0, 5), Vec2(10, 5), d), 0.0);
  EXPECT_DOUBLE_EQ(segment_disc_distance(Vec2(0, 0), Vec2(1, 0), d), std::sqrt(41.0) - 2.0);
}

TEST(Geometry, BearingAndStep) {
  EXPECT_DOUBLE_EQ(bearing(Vec2(0, 0), Vec2(1, 1)), std::numbers::pi / 4);
  EXPECT_DOUBLE_EQ(bearing(Vec2(0, 0), Vec2(-1, 0)), std::numbers::pi);
  EXPECT_DOUBLE_EQ(bearing(Vec2(3, 3), Vec2(3, 3)), 0.0);
  const Vec2 p = step_along(Vec2(1, 2), std::atan2(4.0, 3.0), 5.0);  // eq. (3)
  EXPECT_NEAR(p.x(), 4.0, 1e-12);
  EXPECT_NEAR(p.y(), 6.0, 1e-12);
}

TEST(Geometry, ReflectionMirrorsPositionAndVelocity) {
  Vec2 p(8, 5);
  Vec2 v(4, -1);
  reflect_step(p, v, 0, 10);  // 12 -> mirrored at 10 -> 8
  EXPECT_EQ(p, Vec2(8, 4));
  EXPECT_EQ(v, Vec2(-4, -1));
  Vec2 q(1, 1);
  Vec2 w(-3, -3);
  reflect_step(q, w, 0, 10);  // -2 -> 2 on both axes
  EXPECT_EQ(q, Vec2(2, 2));
  EXPECT_EQ(w, Vec2(3, 3));
}

TEST(Geometry, ReflectionHandlesSpeedsAboveTheCorridor) {
  Vec2 p(1, 5);
  Vec2 v(25, 0);  // 26 -> 2*10-26 = -6 -> 6: two bounces, velocity sign back
  reflect_step(p, v, 0, 10);
  EXPECT_EQ(p, Vec2(6, 5));
  EXPECT_EQ(v, Vec2(25, 0));
  EXPECT_GE(p.x(), 0.0);
  EXPECT_LE(p.x(), 10.0);
}

// The one-root segment-to-box distance against the distance as first written
// (tests/reference/): equal to the bit on random segments near, across, inside and far
// from boxes, zero-length ones included.
TEST(Geometry, SegmentBoxDistanceEqualsTheFirstOneToTheBit) {
  Rng rng(20);
  int touching = 0;
  for (int i = 0; i < 200000; ++i) {
    const Vec2 lo(rng.uniform(-50, 50), rng.uniform(-50, 50));
    const Box box{lo, lo + Vec2(rng.uniform(0, 30), rng.uniform(0, 30))};
    const Vec2 a(rng.uniform(-80, 80), rng.uniform(-80, 80));
    const double len = i % 50 == 0 ? 0.0 : rng.uniform(0, 20);
    const double h = rng.uniform(-std::numbers::pi, std::numbers::pi);
    const Vec2 b = a + len * Vec2(std::cos(h), std::sin(h));
    const double got = segment_box_distance(a, b, box);
    ASSERT_EQ(got, reference::segment_box_distance(a, b, box)) << i;
    touching += got == 0.0 ? 1 : 0;
  }
  EXPECT_GT(touching, 1000);
}

}  // namespace
}  // namespace swarmbench
