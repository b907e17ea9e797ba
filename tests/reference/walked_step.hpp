#pragma once
// A realistic step problem for tests and benchmarks: a world walked some steps by robots
// heading at their predicted goals with random offsets (a stand-in planner), so that
// predictions move, global lists fill and some robots are captured; and the step
// problem of that moment with everything it points to.
#include <cstdint>
#include <vector>

#include "core/perception.hpp"
#include "core/random.hpp"
#include "core/step_problem.hpp"
#include "core/tabu.hpp"
#include "core/world.hpp"

namespace swarmbench::reference {

// n robots at paper problem 25's crowding: W = 500 sqrt(n / 25), m = 2n.
World dense_world(int n, std::uint64_t seed);

class WalkedStep {
 public:
  explicit WalkedStep(World world, std::uint64_t seed = 99);
  // Observes the current step (call once per step, then advance()).
  void observe();
  // The stand-in planner's moves for the observed step, then the world's step.
  void advance();

  const World& world() const { return world_; }
  const Knowledge& knowledge() const { return k_; }
  std::vector<int> active() const;
  // The step problem over `decision`, teammates outside it fixed at `fixed_next`
  // (default: where they stand), its positions by `numerics`.
  StepProblem problem(std::vector<int> decision, std::vector<Vec2> fixed_next = {},
                      Numerics numerics = default_numerics) const;
  // The stand-in planner's move for each robot at the observed step.
  const std::vector<Vec2>& planned() const { return next_; }
  Rng& rng() { return rng_; }

 private:
  World world_;
  Perception perception_;
  StepProblemParams params_;
  GlobalTabuList global_;
  Knowledge k_;
  std::vector<LocalTabuList> local_;
  std::vector<Vec2> next_;
  Rng rng_;
};

}  // namespace swarmbench::reference
