#pragma once
// Standard continuous test functions as Objectives, for checking the optimizers against
// known optima and against pagmo2: all have minimum 0.
//   sphere      sum x_i^2                                   on [-5.12, 5.12]^d, at 0
//   rastrigin   10 d + sum (x_i^2 - 10 cos(2 pi x_i))       on [-5.12, 5.12]^d, at 0
//   rosenbrock  sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2   on [-5, 10]^d, at 1 (d >= 2)
// Bounds follow pagmo2's problems of the same names.
#include <memory>
#include <string>
#include <vector>

#include "core/objective.hpp"

namespace swarmbench {

class StandardFunction final : public Objective {
 public:
  enum class Kind { sphere, rastrigin, rosenbrock };
  StandardFunction(Kind kind, int dimension);

  int dimension() const override { return dimension_; }
  Eigen::VectorXd lower_bounds() const override;
  Eigen::VectorXd upper_bounds() const override;
  void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& X,
                Eigen::Ref<Eigen::VectorXd> f) const override;
  double value(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  std::string name() const;

 private:
  Kind kind_;
  int dimension_;
};

// "sphere", "rastrigin" or "rosenbrock"; throws Error otherwise.
StandardFunction::Kind standard_function_kind(const std::string& name);

}  // namespace swarmbench
