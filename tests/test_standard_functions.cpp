#include "scenarios/standard_functions.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace swarmbench {
namespace {

using Kind = StandardFunction::Kind;

TEST(StandardFunctions, KnownValues) {
  const StandardFunction sphere(Kind::sphere, 3);
  EXPECT_DOUBLE_EQ(sphere.value(Eigen::Vector3d(1, 2, 3)), 14.0);
  const StandardFunction rastrigin(Kind::rastrigin, 4);
  EXPECT_NEAR(rastrigin.value(Eigen::VectorXd::Zero(4)), 0.0, 1e-12);
  EXPECT_NEAR(rastrigin.value(Eigen::VectorXd::Ones(4)), 4.0, 1e-12);     // 1 - 10 cos(2 pi) + 10
  EXPECT_NEAR(rastrigin.value(Eigen::VectorXd::Constant(4, 0.5)), 4 * 20.25, 1e-12);
  const StandardFunction rosen(Kind::rosenbrock, 3);
  EXPECT_DOUBLE_EQ(rosen.value(Eigen::VectorXd::Ones(3)), 0.0);
  EXPECT_DOUBLE_EQ(rosen.value(Eigen::VectorXd::Zero(3)), 2.0);
  EXPECT_EQ(rosen.lower_bounds()(0), -5.0);
  EXPECT_EQ(rosen.upper_bounds()(2), 10.0);
  EXPECT_EQ(rastrigin.lower_bounds()(0), -5.12);
  EXPECT_EQ(rosen.name(), "rosenbrock-3");
}

TEST(StandardFunctions, BatchMatchesPointwise) {
  const StandardFunction f(Kind::rastrigin, 2);
  Eigen::MatrixXd X(2, 3);
  X << 0.1, -2.0, 3.3, 0.7, 1.0, -4.4;
  Eigen::VectorXd v(3);
  f.evaluate(X, v);
  for (Eigen::Index j = 0; j < 3; ++j) EXPECT_EQ(v(j), f.value(X.col(j)));
}

TEST(StandardFunctions, BadNamesAndDimensions) {
  EXPECT_THROW(standard_function_kind("ackley"), Error);
  EXPECT_THROW(StandardFunction(Kind::rosenbrock, 1), Error);
  EXPECT_EQ(standard_function_kind("sphere"), Kind::sphere);
}

}  // namespace
}  // namespace swarmbench
