#include "scenarios/standard_functions.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"

namespace swarmbench {

StandardFunction::StandardFunction(Kind kind, int dimension) : kind_(kind), dimension_(dimension) {
  require_in_range("function.dimension", dimension, kind == Kind::rosenbrock ? 2 : 1, 100000);
}

Eigen::VectorXd StandardFunction::lower_bounds() const {
  return Eigen::VectorXd::Constant(dimension_, kind_ == Kind::rosenbrock ? -5.0 : -5.12);
}

Eigen::VectorXd StandardFunction::upper_bounds() const {
  return Eigen::VectorXd::Constant(dimension_, kind_ == Kind::rosenbrock ? 10.0 : 5.12);
}

double StandardFunction::value(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  switch (kind_) {
    case Kind::sphere:
      return x.squaredNorm();
    case Kind::rastrigin: {
      double s = 10.0 * static_cast<double>(x.size());
      for (Eigen::Index i = 0; i < x.size(); ++i) {
        s += x(i) * x(i) - 10.0 * std::cos(2.0 * std::numbers::pi * x(i));
      }
      return s;
    }
    case Kind::rosenbrock: {
      double s = 0.0;
      for (Eigen::Index i = 0; i + 1 < x.size(); ++i) {
        const double a = x(i + 1) - x(i) * x(i);
        const double b = 1.0 - x(i);
        s += 100.0 * a * a + b * b;
      }
      return s;
    }
  }
  return 0.0;
}

void StandardFunction::evaluate(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                Eigen::Ref<Eigen::VectorXd> f) const {
  for (Eigen::Index j = 0; j < X.cols(); ++j) f(j) = value(X.col(j));
}

std::string StandardFunction::name() const {
  const char* n = kind_ == Kind::sphere ? "sphere" : kind_ == Kind::rastrigin ? "rastrigin" : "rosenbrock";
  return fmt::format("{}-{}", n, dimension_);
}

double FencedFunction::fence_depth(double xi) {
  const double offset = xi - std::floor(xi);  // in [0, 1); bands are (1/4, 3/4)
  return std::min(offset - 0.25, 0.75 - offset) > 0.0 ? std::min(offset - 0.25, 0.75 - offset) : -1.0;
}

void FencedFunction::evaluate(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> f) const {
  for (Eigen::Index j = 0; j < X.cols(); ++j) {
    double penalty = 0.0;
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
      const double depth = fence_depth(X(i, j));
      if (depth > 0.0) penalty += 1.0 + depth;
    }
    f(j) = base_.value(X.col(j)) + 1e4 * penalty;
  }
}

bool FencedFunction::is_tabu(const Eigen::Ref<const Eigen::VectorXd>& x, std::vector<std::uint8_t>* culprits,
                             ScreenScope /*scope*/) const {
  if (culprits != nullptr) culprits->assign(static_cast<std::size_t>(x.size()), 0);
  bool any = false;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (fence_depth(x(i)) <= 0.0) continue;
    any = true;
    if (culprits == nullptr) return true;
    (*culprits)[static_cast<std::size_t>(i)] = 1;
  }
  return any;
}

StandardFunction::Kind standard_function_kind(const std::string& name) {
  if (name == "sphere") return StandardFunction::Kind::sphere;
  if (name == "rastrigin") return StandardFunction::Kind::rastrigin;
  if (name == "rosenbrock") return StandardFunction::Kind::rosenbrock;
  throw Error(fmt::format("function: unknown '{}'; allowed sphere, rastrigin, rosenbrock", name));
}

}  // namespace swarmbench
