#include "core/step_problem.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace swarmbench {

void StepProblemParams::validate() const {
  require_in_range("problem.margin", margin, 0.0, 1e3);
  require_in_range("problem.hard_penalty", hard_penalty, 0.0, 1e12);
  require_in_range("problem.soft_penalty_per_v", soft_penalty_per_v, 0.0, 1e6);
  require_in_range("problem.revisit_radius_per_v", revisit_radius_per_v, 0.0, 10.0);
  require_in_range("problem.memory", memory, 0, 1000);
  require_in_range("problem.budget_per_robot", budget_per_robot, 1, 1'000'000);
  require_in_range("problem.screen_cost", screen_cost, 0.0, 1.0);
}

StepProblem::StepProblem(StepProblemInput input) : input_(std::move(input)) {
  const Knowledge& k = *input_.knowledge;
  const double v = input_.world->robot_speed;
  for (const int i : input_.decision) {
    const Vec2& p = k.robots[i];
    const Vec2& g = k.goals_next[i];
    speed_.push_back(std::min(v, (p - g).norm()));
    heading_.push_back(bearing(p, g));
  }
  for (int j = 0; j < static_cast<int>(k.robots.size()); ++j) {
    const bool decided = std::find(input_.decision.begin(), input_.decision.end(), j) !=
                         input_.decision.end();
    if (k.active[j] != 0 && !decided) others_.push_back(j);
  }
}

Eigen::VectorXd StepProblem::lower_bounds() const {
  return Eigen::VectorXd::Constant(dimension(), -std::numbers::pi);
}

Eigen::VectorXd StepProblem::upper_bounds() const {
  return Eigen::VectorXd::Constant(dimension(), std::numbers::pi);
}

std::vector<Vec2> StepProblem::next_positions(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  std::vector<Vec2> next;
  next.reserve(input_.decision.size());
  for (std::size_t s = 0; s < input_.decision.size(); ++s) {
    const Vec2& p = input_.knowledge->robots[input_.decision[s]];
    next.push_back(step_along(p, heading_[s] + x(static_cast<Eigen::Index>(s)), speed_[s]));
  }
  return next;
}

std::vector<double> StepProblem::headings(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  std::vector<double> out;
  out.reserve(heading_.size());
  for (std::size_t s = 0; s < heading_.size(); ++s) out.push_back(heading_[s] + x(static_cast<Eigen::Index>(s)));
  return out;
}

FitnessTerms StepProblem::terms(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  const Knowledge& k = *input_.knowledge;
  const WorldConfig& w = *input_.world;
  const StepProblemParams& prm = *input_.params;
  const double r = w.robot_radius;
  const double clearance = r + prm.margin;
  const double spacing = 2.0 * r + prm.margin;
  const double rho = prm.revisit_radius_per_v * w.robot_speed;
  const std::vector<Vec2> next = next_positions(x);

  FitnessTerms t;
  auto violate = [&t](double depth) {
    ++t.hard_count;
    t.hard_depth += depth;
  };
  for (std::size_t s = 0; s < next.size(); ++s) {
    const int i = input_.decision[s];
    const Vec2& p = k.robots[i];
    const Vec2& q = next[s];
    t.distance += speed_[s] + (q - k.goals_next[i]).norm();
    for (const Box& region : (*input_.local_tabu)[i].regions) {
      const double d = segment_box_distance(p, q, region);
      if (d < clearance) violate(clearance - d);
    }
    // Teammates by the world's swept test: the closest approach of the two paths.
    for (std::size_t s2 = s + 1; s2 < next.size(); ++s2) {
      const double d = closest_approach(p, q, k.robots[input_.decision[s2]], next[s2]);
      if (d < spacing) violate(spacing - d);
    }
    for (const int j : others_) {
      const double d = closest_approach(p, q, k.robots[j], input_.fixed_next[j]);
      if (d < spacing) violate(spacing - d);
    }
    const double outside = (Vec2::Constant(r) - q).cwiseMax(q - Vec2::Constant(w.width - r))
                               .cwiseMax(0.0)
                               .norm();
    if (outside > 0.0) violate(outside);
    for (const Vec2& seen : input_.global_tabu->visited(i)) {
      if ((q - seen).norm() < rho) ++t.soft_hits;
    }
  }
  const double mu = prm.soft_penalty_per_v * w.robot_speed;
  t.fitness = t.distance + prm.hard_penalty * (t.hard_count + t.hard_depth) + mu * t.soft_hits;
  return t;
}

bool StepProblem::is_tabu(const Eigen::Ref<const Eigen::VectorXd>& x, std::vector<std::uint8_t>* culprits,
                          ScreenScope scope) const {
  const Knowledge& k = *input_.knowledge;
  const double clearance = input_.world->robot_radius + input_.params->margin;
  const double rho = input_.params->revisit_radius_per_v * input_.world->robot_speed;
  const std::vector<Vec2> next = next_positions(x);
  if (culprits != nullptr) culprits->assign(next.size(), 0);
  bool any = false;
  for (std::size_t s = 0; s < next.size(); ++s) {
    const int i = input_.decision[s];
    const Vec2& p = k.robots[i];
    bool tabu = false;
    for (const Box& region : (*input_.local_tabu)[i].regions) {
      // A region the robot already stands in cannot be tabu for it: no heading avoids
      // it, and F's violation depth guides the robot out.
      if (point_box_distance(p, region) < clearance) continue;
      tabu = tabu || segment_box_distance(p, next[s], region) < clearance;
    }
    if (scope == ScreenScope::hard_and_soft) {
      for (const Vec2& seen : input_.global_tabu->visited(i)) {
        tabu = tabu || (seen != p && (next[s] - seen).norm() < rho);
      }
    }
    if (!tabu) continue;
    any = true;
    if (culprits == nullptr) return true;  // the caller only asks whether
    (*culprits)[s] = 1;
  }
  return any;
}

void StepProblem::evaluate(const Eigen::Ref<const Eigen::MatrixXd>& X,
                           Eigen::Ref<Eigen::VectorXd> f) const {
  for (Eigen::Index j = 0; j < X.cols(); ++j) f(j) = terms(X.col(j)).fitness;
  evaluations_ += static_cast<std::size_t>(X.cols());
}

}  // namespace swarmbench
