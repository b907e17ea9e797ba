#pragma once
// The step problem's F and tabu screen as first written: every robot against every
// region, teammate and visited position, with no culling and no per-step constants.
// Kept as the reference the culled StepProblem (core/step_problem.hpp) must equal bit
// for bit (tests/test_step_problem_culling.cpp) and as the baseline of bench/micro. Its
// positions follow input.numerics, so the culled problem is compared at each version;
// bench/micro measures it at v1, as it first ran.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/step_problem.hpp"

namespace swarmbench::reference {

FitnessTerms terms(const StepProblemInput& input, const Eigen::Ref<const Eigen::VectorXd>& x);
bool is_tabu(const StepProblemInput& input, const Eigen::Ref<const Eigen::VectorXd>& x,
             std::vector<std::uint8_t>* culprits, ScreenScope scope);

}  // namespace swarmbench::reference
