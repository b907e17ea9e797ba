#include "core/step_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/error.hpp"

namespace swarmbench {

std::span<const Setting<StepProblemParams>> step_problem_settings() {
  using P = StepProblemParams;
  using Q = const P&;
  static const Setting<P> table[] = {
      {"margin", &P::margin, [](Q) { return SettingRange{0.0, 1e3}; }, "[0, 1000]",
       "safety margin added to r (boxes, local tabu) and 2r (teammates) in F"},
      {"hard_penalty", &P::hard_penalty, [](Q) { return SettingRange{0.0, 1e12}; }, "[0, 1e12]",
       "Lambda, F's weight on hard violations (count + depth)"},
      {"soft_penalty_per_v", &P::soft_penalty_per_v, [](Q) { return SettingRange{0.0, 1e6}; }, "[0, 1e6]",
       "mu / v, F's cost of one global-tabu hit"},
      {"revisit_radius_per_v", &P::revisit_radius_per_v, [](Q) { return SettingRange{0.0, 10.0}; }, "[0, 10]",
       "rho / v, how near a remembered position counts as a revisit"},
      {"memory", &P::memory, [](Q) { return SettingRange{0, 1000}; }, "[0, 1000]",
       "L, the positions the global tabu list keeps"},
      {"budget_per_robot", &P::budget_per_robot, [](Q) { return SettingRange{1, 1'000'000}; }, "[1, 1000000]",
       "evaluations of F per robot in a decision: B = this x robots"},
      {"screen_cost", &P::screen_cost, [](Q) { return SettingRange{0.0, 1.0}; }, "[0, 1]",
       "evaluations charged per tabu-screen call: 1 equal accounting, 0 the paper's free screen"},
  };
  return table;
}

void StepProblemParams::validate() const { validate_settings(*this, step_problem_settings(), "problem."); }

StepProblem::StepProblem(StepProblemInput input) : input_(std::move(input)) {
  const Knowledge& k = *input_.knowledge;
  const WorldConfig& w = *input_.world;
  clearance_ = w.robot_radius + input_.params->margin;
  spacing_ = 2.0 * w.robot_radius + input_.params->margin;
  rho_ = input_.params->revisit_radius_per_v * w.robot_speed;
  double scale = w.width;
  for (const Vec2& p : k.robots) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  slack_ = 1e-9 * (1.0 + scale);
  for (const int i : input_.decision) {
    const Vec2& p = k.robots[i];
    const Vec2& g = k.goals_next[i];
    slots_.push_back({p, g, std::min(w.robot_speed, (p - g).norm()), bearing(p, g), {}, {}, {}, {}, {}, {}});
  }
  cull();
}

namespace {

// Lower bounds, per axis, on the distance from a segment (its extent [lo, hi]) to a
// box, and from the origin to a segment a-b: each a culling test, never an answer.
double axis_gap(const Vec2& lo, const Vec2& hi, const Box& box) {
  return std::max({box.lo.x() - hi.x(), lo.x() - box.hi.x(), box.lo.y() - hi.y(), lo.y() - box.hi.y()});
}
double origin_gap(const Vec2& a, const Vec2& b) {
  const Vec2 lo = a.cwiseMin(b);
  const Vec2 hi = a.cwiseMax(b);
  return std::max({lo.x(), lo.y(), -hi.x(), -hi.y()});
}

// The exact distances, or infinity when the bound already puts them at `cut` or beyond
// (so no test below cut can hold): the segment p-q (extent [lo, hi]) to a box, and the
// closest approach of p-q to the path a-b.
double near_box_distance(const Vec2& p, const Vec2& q, const Vec2& lo, const Vec2& hi, const Box& box, double cut) {
  return axis_gap(lo, hi, box) >= cut ? std::numeric_limits<double>::infinity() : segment_box_distance(p, q, box);
}
double near_approach(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b, double cut) {
  return origin_gap(p - a, q - b) >= cut ? std::numeric_limits<double>::infinity() : closest_approach(p, q, a, b);
}

}  // namespace

void StepProblem::cull() {
  const Knowledge& k = *input_.knowledge;
  std::vector<std::uint8_t> decided(k.robots.size(), 0);
  for (const int i : input_.decision) decided[static_cast<std::size_t>(i)] = 1;
  const auto size = [](const auto& v) { return static_cast<std::uint32_t>(v.size()); };
  for (std::size_t s = 0; s < slots_.size(); ++s) {
    Slot& slot = slots_[s];
    const int i = input_.decision[s];
    // A move of length v_i changes any distance from p_i by at most v_i. F sees every
    // region within reach; the screen leaves out one the robot already stands in.
    const double box_reach = slot.speed + clearance_ + slack_;
    slot.regions.begin = size(regions_);
    slot.screened.begin = size(screened_);
    for (const Box& b : (*input_.local_tabu)[i].regions) {
      const double d = point_box_distance(slot.p, b);
      if (!(d < box_reach)) continue;
      regions_.push_back(b);
      if (!(d < clearance_)) screened_.push_back(b);
    }
    slot.regions.end = size(regions_);
    slot.screened.end = size(screened_);
    slot.mates.begin = size(mates_);
    for (std::size_t s2 = s + 1; s2 < slots_.size(); ++s2) {
      if ((slot.p - slots_[s2].p).norm() < slot.speed + slots_[s2].speed + spacing_ + slack_) {
        mates_.push_back(static_cast<std::uint32_t>(s2));
      }
    }
    slot.mates.end = size(mates_);
    slot.others.begin = size(others_);
    for (std::size_t j = 0; j < k.robots.size(); ++j) {
      if (k.active[j] == 0 || decided[j] != 0) continue;
      const Vec2& pj = k.robots[j];
      const Vec2& qj = input_.fixed_next[j];
      if ((slot.p - pj).norm() < slot.speed + (qj - pj).norm() + spacing_ + slack_) others_.push_back({pj, qj});
    }
    slot.others.end = size(others_);
    // Likewise the global list, and the screen never blames the current position.
    const double visit_reach = slot.speed + rho_ + slack_;
    slot.visited.begin = size(visited_);
    slot.revisits.begin = size(revisits_);
    for (const Vec2& v : input_.global_tabu->visited(i)) {
      if (!((v - slot.p).norm() < visit_reach)) continue;
      visited_.push_back(v);
      if (v != slot.p) revisits_.push_back(v);
    }
    slot.visited.end = size(visited_);
    slot.revisits.end = size(revisits_);
  }
}

Vec2 StepProblem::move_of(std::size_t s, double delta) const {
  return step_along(slots_[s].p, slots_[s].heading + delta, slots_[s].speed);
}

Eigen::VectorXd StepProblem::lower_bounds() const {
  return Eigen::VectorXd::Constant(dimension(), -std::numbers::pi);
}

Eigen::VectorXd StepProblem::upper_bounds() const {
  return Eigen::VectorXd::Constant(dimension(), std::numbers::pi);
}

std::vector<Vec2> StepProblem::next_positions(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  std::vector<Vec2> next;
  next.reserve(slots_.size());
  for (std::size_t s = 0; s < slots_.size(); ++s) next.push_back(move_of(s, x(static_cast<Eigen::Index>(s))));
  return next;
}

std::vector<double> StepProblem::headings(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  std::vector<double> out;
  out.reserve(slots_.size());
  for (std::size_t s = 0; s < slots_.size(); ++s) out.push_back(slots_[s].heading + x(static_cast<Eigen::Index>(s)));
  return out;
}

FitnessTerms StepProblem::terms(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  const WorldConfig& w = *input_.world;
  const StepProblemParams& prm = *input_.params;
  const double r = w.robot_radius;
  const double inner = w.width - r;
  // Grown once per thread, so an evaluation allocates nothing.
  thread_local std::vector<Vec2> next;
  next.resize(slots_.size());
  for (std::size_t s = 0; s < slots_.size(); ++s) next[s] = move_of(s, x(static_cast<Eigen::Index>(s)));

  FitnessTerms t;
  auto violate = [&t](double depth) {
    ++t.hard_count;
    t.hard_depth += depth;
  };
  const double box_cut = clearance_ + slack_;
  const double mate_cut = spacing_ + slack_;
  for (std::size_t s = 0; s < slots_.size(); ++s) {
    const Slot& slot = slots_[s];
    const Vec2& p = slot.p;
    const Vec2& q = next[s];
    t.distance += slot.speed + (q - slot.goal).norm();
    const Vec2 lo = p.cwiseMin(q);
    const Vec2 hi = p.cwiseMax(q);
    for (std::uint32_t b = slot.regions.begin; b < slot.regions.end; ++b) {
      const double d = near_box_distance(p, q, lo, hi, regions_[b], box_cut);
      if (d < clearance_) violate(clearance_ - d);
    }
    // Teammates by the world's swept test: the closest approach of the two paths.
    for (std::uint32_t m = slot.mates.begin; m < slot.mates.end; ++m) {
      const double d = near_approach(p, q, slots_[mates_[m]].p, next[mates_[m]], mate_cut);
      if (d < spacing_) violate(spacing_ - d);
    }
    for (std::uint32_t o = slot.others.begin; o < slot.others.end; ++o) {
      const double d = near_approach(p, q, others_[o].from, others_[o].to, mate_cut);
      if (d < spacing_) violate(spacing_ - d);
    }
    if (!(q.x() >= r && q.x() <= inner && q.y() >= r && q.y() <= inner)) {
      const double outside = (Vec2::Constant(r) - q).cwiseMax(q - Vec2::Constant(inner)).cwiseMax(0.0).norm();
      if (outside > 0.0) violate(outside);
    }
    for (std::uint32_t v = slot.visited.begin; v < slot.visited.end; ++v) {
      if ((q - visited_[v]).norm() < rho_) ++t.soft_hits;
    }
  }
  const double mu = prm.soft_penalty_per_v * w.robot_speed;
  t.fitness = t.distance + prm.hard_penalty * (t.hard_count + t.hard_depth) + mu * t.soft_hits;
  return t;
}

bool StepProblem::slot_is_tabu(const Slot& slot, const Vec2& q, ScreenScope scope) const {
  const Vec2 lo = slot.p.cwiseMin(q);
  const Vec2 hi = slot.p.cwiseMax(q);
  const double box_cut = clearance_ + slack_;
  for (std::uint32_t b = slot.screened.begin; b < slot.screened.end; ++b) {
    if (near_box_distance(slot.p, q, lo, hi, screened_[b], box_cut) < clearance_) return true;
  }
  if (scope == ScreenScope::hard_and_soft) {
    for (std::uint32_t v = slot.revisits.begin; v < slot.revisits.end; ++v) {
      if ((q - revisits_[v]).norm() < rho_) return true;
    }
  }
  return false;
}

// A region the robot already stands in cannot be tabu for it: no heading avoids it, and
// F's violation depth guides the robot out. Likewise its current position in the global
// list. cull() left both out of the screen's lists.
bool StepProblem::screen(const Eigen::Ref<const Eigen::VectorXd>& x, const std::vector<std::uint8_t>* recheck,
                         std::vector<std::uint8_t>* culprits, ScreenScope scope) const {
  if (culprits != nullptr) culprits->assign(slots_.size(), 0);
  bool any = false;
  for (std::size_t s = 0; s < slots_.size(); ++s) {
    if (recheck != nullptr && (*recheck)[s] == 0) continue;
    if (!slot_is_tabu(slots_[s], move_of(s, x(static_cast<Eigen::Index>(s))), scope)) continue;
    any = true;
    if (culprits == nullptr) return true;  // the caller only asks whether
    (*culprits)[s] = 1;
  }
  return any;
}

bool StepProblem::is_tabu(const Eigen::Ref<const Eigen::VectorXd>& x, std::vector<std::uint8_t>* culprits,
                          ScreenScope scope) const {
  return screen(x, nullptr, culprits, scope);
}

bool StepProblem::is_tabu_after_redraw(const Eigen::Ref<const Eigen::VectorXd>& x,
                                       const std::vector<std::uint8_t>& recheck,
                                       std::vector<std::uint8_t>* culprits, ScreenScope scope) const {
  if (recheck.size() != slots_.size()) throw std::logic_error("StepProblem: recheck of wrong dimension");
  return screen(x, &recheck, culprits, scope);
}

void StepProblem::evaluate(const Eigen::Ref<const Eigen::MatrixXd>& X,
                           Eigen::Ref<Eigen::VectorXd> f) const {
  for (Eigen::Index j = 0; j < X.cols(); ++j) f(j) = terms(X.col(j)).fitness;
  evaluations_ += static_cast<std::size_t>(X.cols());
}

}  // namespace swarmbench
