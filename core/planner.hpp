#pragma once
// The planning half of an episode: what the team knows and remembers, and how one
// step's decision problem is posed to an optimizer (protocol §2-3).
//
// A Planner keeps the perception tracks, the global tabu list and the previous step's
// choice (the warm start). plan() observes the world at its current time, builds the
// local tabu lists and the step problem (one centralized problem, or one 1-D problem
// per robot in index order), hands each to the optimizer through an Evaluator with
// budget B = budget_per_robot x (robots in the decision), each screen call charged
// screen_cost of an evaluation, and returns every robot's next position. A local
// policy (core/local_policy.hpp) is asked for the moves instead, each checked to be at
// most v. After the world advances, record() appends the positions reached to the
// global tabu list. One Planner per episode; not thread-safe.
#include <cstddef>
#include <vector>

#include "core/local_policy.hpp"
#include "core/optimizer.hpp"
#include "core/perception.hpp"
#include "core/step_problem.hpp"
#include "core/tabu.hpp"
#include "core/world.hpp"

namespace swarmbench {

enum class PlanningMode { centralized, decentralized };

struct EpisodeOptions {
  StepProblemParams problem;
  PlanningMode mode = PlanningMode::centralized;
  // The oracle's ghost episode: true goal positions at t+1 and no blocking. With the
  // greedy optimizer it is the ideal pursuer of protocol §5.
  bool oracle = false;
};

// What one step's planning decided and what it cost, as the Evaluators counted it.
struct StepPlan {
  std::vector<Vec2> next;       // per robot (captured robots: where they are)
  std::vector<double> delta;    // per robot: the chosen offset x_i (NaN when not active)
  std::vector<double> heading;  // per robot: the chosen heading theta_i (NaN when not active)
  std::size_t evaluations = 0;  // evaluations of F this step
  std::size_t screens = 0;      // tabu-screen calls this step
  double seconds = 0.0;         // wall clock inside the optimizer
  double cpu_seconds = 0.0;     // this thread's CPU time inside the optimizer
};

class Planner {
 public:
  Planner(const World& world, EpisodeOptions options);
  StepPlan plan(const World& world, Optimizer& optimizer, Rng& rng);
  StepPlan plan(const World& world, LocalPolicy& policy);
  void record(const World& world);

 private:
  Knowledge observe(const World& world);

  EpisodeOptions options_;
  Perception perception_;
  GlobalTabuList global_;
  std::vector<double> delta_;  // previous choice per robot
};

}  // namespace swarmbench
