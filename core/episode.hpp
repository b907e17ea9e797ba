#pragma once
// One episode: the loop of perception, tabu memory, step problem, optimizer and world
// (see docs/architecture.md). The episode is a pure function of the world, the
// optimizer, the options and the random engine's state, except for the planning wall
// times it records.
#include "core/optimizer.hpp"
#include "core/random.hpp"
#include "core/recording.hpp"
#include "core/step_problem.hpp"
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

Recording run_episode(World world, Optimizer& optimizer, const EpisodeOptions& options, Rng& rng);

}  // namespace swarmbench
