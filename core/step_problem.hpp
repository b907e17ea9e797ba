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
#include <atomic>
#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/geometry.hpp"
#include "core/objective.hpp"
#include "core/perception.hpp"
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

  void validate() const;
};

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

  // Next positions of the decision's robots, in decision order.
  std::vector<Vec2> next_positions(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  // Their headings theta_i = bearing(p_i -> g_i) + delta_i, in decision order.
  std::vector<double> headings(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  FitnessTerms terms(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  const std::vector<int>& decision() const { return input_.decision; }
  std::size_t evaluations() const { return evaluations_.load(); }

 private:
  StepProblemInput input_;
  std::vector<double> speed_;    // v_i per decision slot
  std::vector<double> heading_;  // bearing to the predicted goal per decision slot
  std::vector<int> others_;      // active robots outside the decision
  mutable std::atomic<std::size_t> evaluations_{0};
};

}  // namespace swarmbench
