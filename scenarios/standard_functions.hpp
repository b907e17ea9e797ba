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

// A standard function behind fences, with a tabu screen, for testing screened search
// away from the step problem. In every coordinate the bands (k + 1/4, k + 3/4) around
// each half-integer are forbidden, a hard constraint like the step problem's local
// tabu lists: f = base + 1e4 * sum over coordinates in a band of (1 + depth), depth the
// distance to the band's nearer edge. The screen blames exactly the coordinates in a
// band (the constraint is separable, as it is per robot in the step problem). The
// base's minimum (0 at the origin for sphere and rastrigin, at 1 for rosenbrock) lies
// outside every band, so the minimum stays 0; Rastrigin's local minima (the integers)
// are each enclosed by fences.
class FencedFunction final : public Objective {
 public:
  explicit FencedFunction(StandardFunction base) : base_(std::move(base)) {}
  int dimension() const override { return base_.dimension(); }
  Eigen::VectorXd lower_bounds() const override { return base_.lower_bounds(); }
  Eigen::VectorXd upper_bounds() const override { return base_.upper_bounds(); }
  void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> f) const override;
  bool has_tabu_screen() const override { return true; }
  bool is_tabu(const Eigen::Ref<const Eigen::VectorXd>& x, std::vector<std::uint8_t>* culprits = nullptr,
               ScreenScope scope = ScreenScope::hard_and_soft) const override;
  std::string name() const { return base_.name() + "-fenced"; }
  // The depth of x_i inside a band, or a negative number when it is outside all.
  static double fence_depth(double xi);

 private:
  StandardFunction base_;
};

// "sphere", "rastrigin" or "rosenbrock"; throws Error otherwise.
StandardFunction::Kind standard_function_kind(const std::string& name);

}  // namespace swarmbench
