#pragma once
// The paper's 25 problems of Table 1 (protocol §6) and the seeds of protocol §8.
#include <cstdint>

#include "scenarios/generator.hpp"

namespace swarmbench {

inline constexpr int paper_problem_count = 25;

// n = 5 (1 + floor((p-1)/5)), m = 10 (1 + (p-1) mod 5), v = 16; throws outside 1..25.
ScenarioParams paper_problem(int problem);

// The world of (master seed, problem id, run): the same triple always gives the same world.
World seeded_world(const ScenarioParams& params, std::uint64_t master, int problem, int run);

}  // namespace swarmbench
