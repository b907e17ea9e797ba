#pragma once
// The decision problem of one step (protocol §3), as an Objective.
//
// Encoding: x = (delta_1 .. delta_d) in [-pi, pi]^d, one heading offset per robot in
// the decision (all active robots when centralized, one robot when decentralized).
// Robot i heads at theta_i = bearing(p_i -> g_i) + delta_i, where g_i is its predicted
// goal at t+1, with speed v_i = min(v, ||p_i - g_i||), so x = 0 goes straight at it.
// Next position (eq. 3): p'_i = p_i + v_i (cos theta_i, sin theta_i).
// Objective (eq. 4): D(x) = sum_i [v_i + ||p'_i - g_i||].
// Hard constraints, each violation adding 1 + its depth:
//   (a) local tabu: the segment p_i -> p'_i within r + margin of a region of robot i's
//       local list; (b) teammates: the paths p_i -> p'_i and p_j -> q_j come closer
//       than 2r + margin (the world's swept test) for another active robot j, q_j its
//       decided p'_j or, outside the decision, its fixed next position;
//   (c) workspace: p'_i outside [r, W - r]^2 (depth: the distance outside).
// Soft constraint: p'_i within rho of one of robot i's global-tabu positions, mu each.
// F(x) = D(x) + Lambda * (hard count + hard depth) + mu * soft hits.
//
// One column of a batch is one evaluation of F; evaluations() counts them all
// (atomically, so concurrent evaluate() calls are safe).
//
// Culling: the constructor keeps, per robot of the decision, only the regions,
// teammates and visited positions its move of length v_i can bring within reach of a
// violation (with a slack far above rounding), in their original order; per candidate a
// bounding-box test skips most of those before the exact distance. What is skipped
// could not have violated, and what is kept is computed by the same expressions in the
// same order, so F and the screen are bit for bit those of the unculled evaluator
// (tests/reference/, asserted in tests/test_step_problem_culling.cpp). An evaluation
// allocates nothing (after the first on a thread).
//
// Positions: F turns every robot's heading into a position, two robots at a time
// (core/trig.hpp). The screen keeps, per thread, the positions it computed for each robot
// and offset (a small table per robot, keyed by the offset's bits), and F takes a
// position from there when the screen computed it already: a candidate screened and
// then evaluated turns its headings into positions once. Either way the position is the
// same function of the offset, so the table changes no bit, only the time. The problem reads what `input` points
// to when it is constructed; later changes to those lists are not seen.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/geometry.hpp"
#include "core/numerics.hpp"
#include "core/objective.hpp"
#include "core/perception.hpp"
#include "core/settings.hpp"
#include "core/tabu.hpp"
#include "core/world.hpp"

namespace swarmbench {

// The named parameters of F and of the per-step budget; defaults are protocol §3's.
struct StepProblemParams {
  double margin = 1.0;              // safety margin added to r and 2r
  double hard_penalty = 1e4;        // Lambda
  double soft_penalty_per_v = 1.0;  // mu = soft_penalty_per_v * v
  double revisit_radius_per_v = 0.25;  // rho = revisit_radius_per_v * v
  int memory = 8;                   // L, positions in the global tabu list
  int budget_per_robot = 80;        // B = budget_per_robot * robots in the decision
  double screen_cost = 1.0;         // evaluations charged per tabu-screen call (protocol §3)

  // Throws Error naming the first field ("problem.<key>") out of range.
  void validate() const;
};

// StepProblemParams's settings, in validation order.
std::span<const Setting<StepProblemParams>> step_problem_settings();

struct FitnessTerms {
  double distance = 0.0;  // D(x)
  int hard_count = 0;
  double hard_depth = 0.0;
  int soft_hits = 0;
  double fitness = 0.0;  // F(x)
};

struct StepProblemInput {
  const WorldConfig* world = nullptr;
  const StepProblemParams* params = nullptr;
  const Knowledge* knowledge = nullptr;
  const std::vector<LocalTabuList>* local_tabu = nullptr;
  const GlobalTabuList* global_tabu = nullptr;
  std::vector<int> decision;     // robots whose delta is decided, in order
  std::vector<Vec2> fixed_next;  // per robot: where a robot outside the decision will be
  Numerics numerics = default_numerics;  // how headings become positions (core/trig.hpp)
};

class StepProblem final : public Objective {
 public:
  explicit StepProblem(StepProblemInput input);

  int dimension() const override { return static_cast<int>(input_.decision.size()); }
  Eigen::VectorXd lower_bounds() const override;
  Eigen::VectorXd upper_bounds() const override;
  void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& X,
                Eigen::Ref<Eigen::VectorXd> f) const override;
  // The tabu screen: some robot's move violates its local list (constraint a) for a
  // region it does not already stand in, or (scope hard_and_soft) lands within rho of
  // one of its global-list positions other than its current one. Both exceptions are
  // situations no heading can avoid; F still penalizes them. Teammates (b) and the
  // workspace (c) are left to F: the paper's tabu lists hold obstacles and visits.
  bool has_tabu_screen() const override { return true; }
  bool is_tabu(const Eigen::Ref<const Eigen::VectorXd>& x, std::vector<std::uint8_t>* culprits = nullptr,
               ScreenScope scope = ScreenScope::hard_and_soft) const override;
  // Separable: robot s's verdict depends on delta_s alone, so only `recheck`'s robots are
  // screened.
  bool is_tabu_after_redraw(const Eigen::Ref<const Eigen::VectorXd>& x, const std::vector<std::uint8_t>& recheck,
                            std::vector<std::uint8_t>* culprits, ScreenScope scope) const override;

  // Next positions of the decision's robots, in decision order.
  std::vector<Vec2> next_positions(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  // Their headings theta_i = bearing(p_i -> g_i) + delta_i, in decision order.
  std::vector<double> headings(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  FitnessTerms terms(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  const std::vector<int>& decision() const { return input_.decision; }
  const StepProblemInput& input() const { return input_; }
  std::size_t evaluations() const { return evaluations_.load(); }

 private:
  // Index ranges into the flat per-step lists below, one set per decision slot.
  struct Range {
    std::uint32_t begin = 0;
    std::uint32_t end = 0;
  };
  struct Slot {
    Vec2 p;
    Vec2 goal;        // predicted at t+1
    double speed;     // v_i
    double heading;   // bearing to the goal
    Range regions;    // F: local-list regions within reach
    Range screened;   // screen: those the robot does not stand in
    Range mates;      // decided teammates s2 > s within reach
    Range others;     // paths of robots outside the decision within reach
    Range visited;    // F: global-list positions within reach
    Range revisits;   // screen: those other than the current position
  };
  struct Path {
    Vec2 from;
    Vec2 to;
  };

  void cull();
  bool screen(const Eigen::Ref<const Eigen::VectorXd>& x, const std::vector<std::uint8_t>* recheck,
              std::vector<std::uint8_t>* culprits, ScreenScope scope) const;
  bool slot_is_tabu(const Slot& slot, const Vec2& q, ScreenScope scope) const;
  struct Scratch;  // one thread's buffers and position table (step_problem.cpp)
  static Scratch& scratch();  // this thread's
  Vec2 move_of(std::size_t s, double delta) const;
  bool within_rho(const Vec2& q, const Vec2& v) const;
  // out[k] = the move of slot slots[k] (of slot k when slots is null) for x, k < n, two
  // at a time.
  void moves_into(const Eigen::Ref<const Eigen::VectorXd>& x, const std::uint32_t* slots, std::size_t n,
                  Vec2* out, Scratch& t) const;
  // out[s] for every slot: from the screen's table where it has one, else computed.
  void positions(const Eigen::Ref<const Eigen::VectorXd>& x, Vec2* out, Scratch& t) const;
  FitnessTerms terms(const Eigen::Ref<const Eigen::VectorXd>& x, Scratch& t) const;

  StepProblemInput input_;
  std::uint64_t id_ = 0;    // unique per problem: the key of the per-thread position table
  double clearance_ = 0.0;  // r + margin
  double spacing_ = 0.0;    // 2r + margin
  double rho_ = 0.0;
  double rho_sq_low_ = 0.0;   // below: within rho for sure; above rho_sq_high_: not
  double rho_sq_high_ = 0.0;
  double slack_ = 0.0;      // added to every culling bound, far above rounding
  std::vector<Slot> slots_;
  std::vector<Box> regions_;
  std::vector<Box> screened_;
  std::vector<std::uint32_t> mates_;
  std::vector<Path> others_;
  std::vector<Vec2> visited_;
  std::vector<Vec2> revisits_;
  mutable std::atomic<std::size_t> evaluations_{0};
};

}  // namespace swarmbench
