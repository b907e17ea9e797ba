#pragma once
// The framework's meter between an optimizer and its objective.
//
// It is the only way an optimizer can evaluate, so the budget is a hard limit that
// no algorithm can exceed: a batch is cut at the remaining budget and the caller is
// told how many columns were evaluated. It also keeps the best point evaluated so
// far, which is the optimizer's answer: an algorithm cannot report a fitness it did
// not pay for. Candidates must be finite and inside the bounds (a violation is a bug
// in the optimizer and throws std::logic_error). Not thread-safe: one per thread.
#include <cstddef>

#include <Eigen/Core>

#include "core/objective.hpp"

namespace swarmbench {

class Evaluator {
 public:
  Evaluator(const Objective& objective, std::size_t budget);

  int dimension() const { return dimension_; }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  std::size_t budget() const { return budget_; }
  std::size_t used() const { return used_; }
  std::size_t remaining() const { return budget_ - used_; }

  // Evaluates the first min(cols, remaining()) columns of X in order; f is resized to
  // that count. Returns the count.
  std::size_t evaluate(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::VectorXd& f);
  // One candidate; returns false (and leaves value alone) when the budget is spent.
  bool evaluate(const Eigen::VectorXd& x, double& value);

  // The objective's tabu screen; costs no evaluation, but is counted in screened().
  bool is_tabu(const Eigen::Ref<const Eigen::VectorXd>& x,
               std::vector<std::uint8_t>* culprits = nullptr);
  std::size_t screened() const { return screened_; }

  bool has_best() const { return used_ > 0; }
  const Eigen::VectorXd& best_x() const { return best_x_; }
  double best_f() const { return best_f_; }

 private:
  const Objective& objective_;
  int dimension_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  std::size_t budget_;
  std::size_t used_ = 0;
  std::size_t screened_ = 0;
  Eigen::VectorXd best_x_;
  double best_f_;
};

}  // namespace swarmbench
