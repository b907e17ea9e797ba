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
//
// With ConvergenceOptions, the step problems of the sampled steps are traced
// (core/convergence.hpp): the episode's own solve, and each probe's solve of the same
// problem aside, on a fresh copy of it with the same budget, warm start and accounting
// and its own random engine. Nothing a probe does reaches the episode, so an episode is
// the same, bit for bit, with or without tracing.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/convergence.hpp"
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
  Numerics numerics = default_numerics;  // F's positions (the engine's sampler is the Rng's)
};

// Another optimizer that solves the sampled steps' problems aside. Its engine derives
// from `stream` (the experiments use the hash of its algorithm's name, as an episode's
// seed does), never from `solver`, an index that renumbering the algorithms changes.
struct ConvergenceProbe {
  int solver = 0;
  Optimizer* optimizer = nullptr;
  std::uint64_t stream = 0;
};

struct ConvergenceOptions {
  int every = 0;   // 0: off; else the steps t with t % every == 0 are traced
  int solver = 0;  // the episode's own optimizer's index in the traces
  std::vector<ConvergenceProbe> probes;
  std::uint64_t seed = 0;  // a probe's engine: Rng(probe_seed(seed, t, part, stream))
};
std::uint64_t probe_seed(std::uint64_t seed, int step, int part, std::uint64_t stream);

// What one step's planning decided and what it cost, as the Evaluators counted it.
struct StepPlan {
  std::vector<Vec2> next;       // per robot (captured robots: where they are)
  std::vector<double> delta;    // per robot: the chosen offset x_i (NaN when not active)
  std::vector<double> heading;  // per robot: the chosen heading theta_i (NaN when not active)
  std::size_t evaluations = 0;  // evaluations of F this step
  std::size_t screens = 0;      // tabu-screen calls this step
  double seconds = 0.0;         // wall clock inside the optimizer
  double cpu_seconds = 0.0;     // this thread's CPU time inside the optimizer (probes aside)
  std::vector<ConvergenceTrace> traces;  // sampled steps only: the own solve, then the probes'
};

class Planner {
 public:
  // `convergence` (may be null) must outlive the Planner.
  Planner(const World& world, EpisodeOptions options, const ConvergenceOptions* convergence = nullptr);
  StepPlan plan(const World& world, Optimizer& optimizer, Rng& rng);
  StepPlan plan(const World& world, LocalPolicy& policy);
  void record(const World& world);

 private:
  Knowledge observe(const World& world);

  EpisodeOptions options_;
  const ConvergenceOptions* convergence_;
  Perception perception_;
  GlobalTabuList global_;
  std::vector<double> delta_;  // previous choice per robot
};

}  // namespace swarmbench
