#include "core/evaluator.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace swarmbench {
namespace {

class Sphere final : public Objective {
 public:
  int dimension() const override { return 2; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Constant(2, -1); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Constant(2, 1); }
  void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> f) const override {
    f = X.colwise().squaredNorm().transpose();
    calls += X.cols();
  }
  mutable Eigen::Index calls = 0;
};

TEST(Evaluator, CutsBatchesAtTheBudget) {
  Sphere s;
  Evaluator e(s, 7);
  Eigen::MatrixXd X = Eigen::MatrixXd::Constant(2, 10, 0.5);
  Eigen::VectorXd f;
  EXPECT_EQ(e.evaluate(X, f), 7U);
  EXPECT_EQ(f.size(), 7);
  EXPECT_EQ(e.remaining(), 0U);
  EXPECT_EQ(e.evaluate(X, f), 0U);
  double v = -1;
  EXPECT_FALSE(e.evaluate(Eigen::VectorXd::Zero(2), v));
  EXPECT_EQ(v, -1);
  EXPECT_EQ(s.calls, 7);  // the objective never saw more than the budget
}

TEST(Evaluator, KeepsTheBestPointEvaluated) {
  Sphere s;
  Evaluator e(s, 10);
  EXPECT_FALSE(e.has_best());
  Eigen::MatrixXd X(2, 3);
  X << 0.5, 0.1, -0.9, 0.5, 0.2, 0.0;
  Eigen::VectorXd f;
  e.evaluate(X, f);
  ASSERT_TRUE(e.has_best());
  EXPECT_DOUBLE_EQ(e.best_f(), 0.05);
  EXPECT_EQ(e.best_x(), X.col(1));
  double v = 0;
  EXPECT_TRUE(e.evaluate(Eigen::VectorXd::Zero(2), v));
  EXPECT_EQ(e.best_f(), 0.0);
  EXPECT_EQ(e.used(), 4U);
}

TEST(Evaluator, RejectsCandidatesOutsideTheBox) {
  Sphere s;
  Evaluator e(s, 10);
  Eigen::VectorXd f;
  EXPECT_THROW(e.evaluate(Eigen::MatrixXd::Constant(2, 1, 1.5), f), std::logic_error);
  EXPECT_THROW(e.evaluate(Eigen::MatrixXd::Constant(2, 1, std::nan("")), f), std::logic_error);
  EXPECT_THROW(e.evaluate(Eigen::MatrixXd::Zero(3, 1), f), std::logic_error);
  EXPECT_EQ(e.used(), 0U);
}

}  // namespace
}  // namespace swarmbench
