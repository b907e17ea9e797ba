#include "core/step_problem.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/error.hpp"
#include "core/trig.hpp"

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

namespace {

std::atomic<std::uint64_t> problems_made{0};

}  // namespace

// One thread's scratch for the step problems it evaluates: the screen's positions per
// robot and offset (direct-mapped, `ways` per robot, keyed by the offset's bits), and
// the buffers of one evaluation. One table serves one problem at a time: a problem that
// finds another's there starts it afresh.
struct StepProblem::Scratch {
  static constexpr std::size_t ways = 64;
  static constexpr std::uint64_t empty = ~std::uint64_t{0};  // a NaN's bits: never a finite offset's
  std::uint64_t owner = 0;
  std::vector<std::uint64_t> keys;
  std::vector<Vec2> moves;
  std::vector<Vec2> next;
  std::vector<std::uint32_t> wanted;
  std::vector<Vec2> computed;
  std::vector<double> angle, cos, sin;

  // Where slot s's position for an offset of these bits is kept.
  static std::size_t at(std::size_t s, std::uint64_t bits) {
    return s * ways + static_cast<std::size_t>((bits * 0x9E3779B97F4A7C15ULL) >> 58U);
  }
  void bind(std::uint64_t id, std::size_t slots) {
    if (owner == id) return;
    owner = id;
    keys.assign(slots * ways, empty);
    moves.resize(slots * ways);
  }
};

StepProblem::Scratch& StepProblem::scratch() {
  static_assert(Scratch::ways == 64, "at() keeps the hash's top 6 bits");
  thread_local Scratch s;
  return s;
}

namespace {

std::uint64_t bits_of(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

}  // namespace

StepProblem::StepProblem(StepProblemInput input) : input_(std::move(input)), id_(++problems_made) {
  const Knowledge& k = *input_.knowledge;
  const WorldConfig& w = *input_.world;
  clearance_ = w.robot_radius + input_.params->margin;
  spacing_ = 2.0 * w.robot_radius + input_.params->margin;
  rho_ = input_.params->revisit_radius_per_v * w.robot_speed;
  rho_sq_low_ = rho_ * rho_ * (1.0 - 1e-12);
  rho_sq_high_ = rho_ * rho_ * (1.0 + 1e-12);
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

// A move p -> q as the box tests cull it: its extent [lo, hi], and its normal n = (q - p)
// rotated a quarter turn, by which the line through p and q is at least
// (|n.(c - p)| - |n.x| h.x - |n.y| h.y) / |n| from a box of centre c and half-size h (the
// separating axis of a segment and a box). Both bounds are lower bounds on the exact
// distance; the normal's is kept only when the move is long enough (|n| >= 1e-3) that
// its rounding, about 1e-13 here, stays far below the slack in every cut.
struct MoveBounds {
  Vec2 p, q, lo, hi, n;
  double twice_cut_len = std::numeric_limits<double>::infinity();  // 2 cut |n| (rounded up), or off

  MoveBounds(const Vec2& from, const Vec2& to, double speed, double cut)
      : p(from), q(to), lo(from.cwiseMin(to)), hi(from.cwiseMax(to)), n(from.y() - to.y(), to.x() - from.x()) {
    if (speed >= 1e-3) twice_cut_len = 2.0 * cut * speed * (1.0 + 1e-9);
  }
  // With c and h doubled (lo + hi, hi - lo), so no halving rounds.
  bool normal_separates(const Box& box) const {
    const Vec2 c2 = box.lo + box.hi - 2.0 * p;
    const Vec2 h2 = box.hi - box.lo;
    return std::abs(n.dot(c2)) - std::abs(n.x()) * h2.x() - std::abs(n.y()) * h2.y() >= twice_cut_len;
  }
};

// The exact distances, or infinity when a bound already puts them at `cut` or beyond
// (so no test below cut can hold): the move to a box, and the closest approach of p-q
// to the path a-b.
double near_box_distance(const MoveBounds& m, const Box& box, double cut) {
  if (axis_gap(m.lo, m.hi, box) >= cut || m.normal_separates(box)) return std::numeric_limits<double>::infinity();
  return segment_box_distance(m.p, m.q, box);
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

bool StepProblem::within_rho(const Vec2& q, const Vec2& v) const {
  // (q - v).norm() < rho, its root taken only in the band where rounding could decide.
  const double d2 = (q - v).squaredNorm();
  if (d2 < rho_sq_low_) return true;
  if (d2 > rho_sq_high_) return false;
  return std::sqrt(d2) < rho_;
}

Vec2 StepProblem::move_of(std::size_t s, double delta) const {
  return step_along(slots_[s].p, slots_[s].heading + delta, slots_[s].speed, input_.numerics);
}

void StepProblem::moves_into(const Eigen::Ref<const Eigen::VectorXd>& x, const std::uint32_t* slots, std::size_t n,
                             Vec2* out, Scratch& t) const {
  const auto slot_at = [slots](std::size_t k) { return slots == nullptr ? k : slots[k]; };
  if (input_.numerics == Numerics::v1) {
    for (std::size_t k = 0; k < n; ++k) out[k] = move_of(slot_at(k), x(static_cast<Eigen::Index>(slot_at(k))));
    return;
  }
  t.angle.resize(n);
  t.cos.resize(n);
  t.sin.resize(n);
  for (std::size_t k = 0; k < n; ++k) t.angle[k] = slots_[slot_at(k)].heading + x(static_cast<Eigen::Index>(slot_at(k)));
  sincos_n(t.angle.data(), n, t.cos.data(), t.sin.data(), input_.numerics);
  for (std::size_t k = 0; k < n; ++k) {
    const Slot& slot = slots_[slot_at(k)];
    out[k] = slot.p + slot.speed * Vec2(t.cos[k], t.sin[k]);
  }
}

void StepProblem::positions(const Eigen::Ref<const Eigen::VectorXd>& x, Vec2* out, Scratch& t) const {
  if (t.owner != id_) {  // nothing screened on this thread: every move computed
    moves_into(x, nullptr, slots_.size(), out, t);
    return;
  }
  t.wanted.clear();
  for (std::size_t s = 0; s < slots_.size(); ++s) {
    const std::uint64_t b = bits_of(x(static_cast<Eigen::Index>(s)));
    const std::size_t at = Scratch::at(s, b);
    if (t.keys[at] == b) {
      out[s] = t.moves[at];
    } else {
      t.wanted.push_back(static_cast<std::uint32_t>(s));
    }
  }
  if (t.wanted.empty()) return;
  t.computed.resize(t.wanted.size());
  moves_into(x, t.wanted.data(), t.wanted.size(), t.computed.data(), t);
  for (std::size_t k = 0; k < t.wanted.size(); ++k) out[t.wanted[k]] = t.computed[k];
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

FitnessTerms StepProblem::terms(const Eigen::Ref<const Eigen::VectorXd>& x) const { return terms(x, scratch()); }

FitnessTerms StepProblem::terms(const Eigen::Ref<const Eigen::VectorXd>& x, Scratch& scratch) const {
  const WorldConfig& w = *input_.world;
  const StepProblemParams& prm = *input_.params;
  const double r = w.robot_radius;
  const double inner = w.width - r;
  // Grown once per thread, so an evaluation allocates nothing.
  std::vector<Vec2>& next = scratch.next;
  next.resize(slots_.size());
  positions(x, next.data(), scratch);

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
    const MoveBounds move(p, q, slot.speed, box_cut);
    for (std::uint32_t b = slot.regions.begin; b < slot.regions.end; ++b) {
      const double d = near_box_distance(move, regions_[b], box_cut);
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
      if (within_rho(q, visited_[v])) ++t.soft_hits;
    }
  }
  const double mu = prm.soft_penalty_per_v * w.robot_speed;
  t.fitness = t.distance + prm.hard_penalty * (t.hard_count + t.hard_depth) + mu * t.soft_hits;
  return t;
}

bool StepProblem::slot_is_tabu(const Slot& slot, const Vec2& q, ScreenScope scope) const {
  const double box_cut = clearance_ + slack_;
  const MoveBounds move(slot.p, q, slot.speed, box_cut);
  for (std::uint32_t b = slot.screened.begin; b < slot.screened.end; ++b) {
    if (near_box_distance(move, screened_[b], box_cut) < clearance_) return true;
  }
  if (scope == ScreenScope::hard_and_soft) {
    for (std::uint32_t v = slot.revisits.begin; v < slot.revisits.end; ++v) {
      if (within_rho(q, revisits_[v])) return true;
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
  Scratch& t = scratch();
  t.bind(id_, slots_.size());
  // Every screened robot's move first (independent, so the sines overlap), each kept
  // in the table for F; then the tests.
  t.wanted.clear();
  for (std::size_t s = 0; s < slots_.size(); ++s) {
    if (recheck == nullptr || (*recheck)[s] != 0) t.wanted.push_back(static_cast<std::uint32_t>(s));
  }
  t.computed.resize(t.wanted.size());
  moves_into(x, t.wanted.data(), t.wanted.size(), t.computed.data(), t);
  for (std::size_t k = 0; k < t.wanted.size(); ++k) {
    const std::uint64_t b = bits_of(x(static_cast<Eigen::Index>(t.wanted[k])));
    const std::size_t at = Scratch::at(t.wanted[k], b);
    t.keys[at] = b;
    t.moves[at] = t.computed[k];
  }
  bool any = false;
  for (std::size_t k = 0; k < t.wanted.size(); ++k) {
    if (!slot_is_tabu(slots_[t.wanted[k]], t.computed[k], scope)) continue;
    any = true;
    if (culprits == nullptr) return true;  // the caller only asks whether
    (*culprits)[t.wanted[k]] = 1;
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
  Scratch& t = scratch();
  for (Eigen::Index j = 0; j < X.cols(); ++j) f(j) = terms(X.col(j), t).fitness;
  evaluations_ += static_cast<std::size_t>(X.cols());
}

}  // namespace swarmbench
