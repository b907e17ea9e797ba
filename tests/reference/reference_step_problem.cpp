#include "tests/reference/reference_step_problem.hpp"

#include <algorithm>

#include "core/trig.hpp"
#include "tests/reference/reference_geometry.hpp"

namespace swarmbench::reference {
namespace {

struct Moves {
  std::vector<double> speed;
  std::vector<Vec2> next;
};

Moves moves(const StepProblemInput& in, const Eigen::Ref<const Eigen::VectorXd>& x) {
  const Knowledge& k = *in.knowledge;
  Moves m;
  for (std::size_t s = 0; s < in.decision.size(); ++s) {
    const Vec2& p = k.robots[in.decision[s]];
    const Vec2& g = k.goals_next[in.decision[s]];
    m.speed.push_back(std::min(in.world->robot_speed, (p - g).norm()));
    m.next.push_back(step_along(p, bearing(p, g) + x(static_cast<Eigen::Index>(s)), m.speed.back(), in.numerics));
  }
  return m;
}

}  // namespace

FitnessTerms terms(const StepProblemInput& in, const Eigen::Ref<const Eigen::VectorXd>& x) {
  const Knowledge& k = *in.knowledge;
  const WorldConfig& w = *in.world;
  const StepProblemParams& prm = *in.params;
  const double r = w.robot_radius;
  const double clearance = r + prm.margin;
  const double spacing = 2.0 * r + prm.margin;
  const double rho = prm.revisit_radius_per_v * w.robot_speed;
  const Moves m = moves(in, x);
  const std::vector<Vec2>& next = m.next;
  std::vector<int> others;
  for (int j = 0; j < static_cast<int>(k.robots.size()); ++j) {
    const bool decided = std::find(in.decision.begin(), in.decision.end(), j) != in.decision.end();
    if (k.active[j] != 0 && !decided) others.push_back(j);
  }

  FitnessTerms t;
  auto violate = [&t](double depth) {
    ++t.hard_count;
    t.hard_depth += depth;
  };
  for (std::size_t s = 0; s < next.size(); ++s) {
    const int i = in.decision[s];
    const Vec2& p = k.robots[i];
    const Vec2& q = next[s];
    t.distance += m.speed[s] + (q - k.goals_next[i]).norm();
    for (const Box& region : (*in.local_tabu)[i].regions) {
      const double d = reference::segment_box_distance(p, q, region);
      if (d < clearance) violate(clearance - d);
    }
    for (std::size_t s2 = s + 1; s2 < next.size(); ++s2) {
      const double d = closest_approach(p, q, k.robots[in.decision[s2]], next[s2]);
      if (d < spacing) violate(spacing - d);
    }
    for (const int j : others) {
      const double d = closest_approach(p, q, k.robots[j], in.fixed_next[j]);
      if (d < spacing) violate(spacing - d);
    }
    const double outside = (Vec2::Constant(r) - q).cwiseMax(q - Vec2::Constant(w.width - r)).cwiseMax(0.0).norm();
    if (outside > 0.0) violate(outside);
    for (const Vec2& seen : in.global_tabu->visited(i)) {
      if ((q - seen).norm() < rho) ++t.soft_hits;
    }
  }
  const double mu = prm.soft_penalty_per_v * w.robot_speed;
  t.fitness = t.distance + prm.hard_penalty * (t.hard_count + t.hard_depth) + mu * t.soft_hits;
  return t;
}

bool is_tabu(const StepProblemInput& in, const Eigen::Ref<const Eigen::VectorXd>& x,
             std::vector<std::uint8_t>* culprits, ScreenScope scope) {
  const Knowledge& k = *in.knowledge;
  const double clearance = in.world->robot_radius + in.params->margin;
  const double rho = in.params->revisit_radius_per_v * in.world->robot_speed;
  const std::vector<Vec2> next = moves(in, x).next;
  if (culprits != nullptr) culprits->assign(next.size(), 0);
  bool any = false;
  for (std::size_t s = 0; s < next.size(); ++s) {
    const int i = in.decision[s];
    const Vec2& p = k.robots[i];
    bool tabu = false;
    for (const Box& region : (*in.local_tabu)[i].regions) {
      if (point_box_distance(p, region) < clearance) continue;
      tabu = tabu || reference::segment_box_distance(p, next[s], region) < clearance;
    }
    if (scope == ScreenScope::hard_and_soft) {
      for (const Vec2& seen : in.global_tabu->visited(i)) {
        tabu = tabu || (seen != p && (next[s] - seen).norm() < rho);
      }
    }
    if (!tabu) continue;
    any = true;
    if (culprits == nullptr) return true;
    (*culprits)[s] = 1;
  }
  return any;
}

}  // namespace swarmbench::reference
