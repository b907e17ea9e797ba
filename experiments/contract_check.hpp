#pragma once
// The Optimizer contract as checks a user runs on their own algorithm
// (`swarmbench check ALGORITHM`; docs/extending.md). For every algorithm:
// - parameters: built with its listed defaults it reports exactly them (parameters()),
//   and a change of any one parameter reaches it.
// For a searcher, also:
// - budget: on real step problems (paper worlds, both planning modes) and on standard
//   functions with and without a tabu screen, at screen_cost 0 and 1, evaluations plus
//   screen_cost x screen calls never exceed the budget, counted by the objective itself;
// - determinism: the same seed gives the same answer, and tasks run on 1 and on 2
//   threads give the same values, bit for bit;
// - warm start and bounds: the warm start's columns are the first candidates
//   evaluated, and every candidate lies inside the box;
// - check_budget: every budget it accepts (from 1 to 80, and with each integer
//   parameter at the top of its range) runs and evaluates something; a refusal is an
//   Error that names the parameter ("<name>.<parameter>: ...").
// A local policy gets the determinism check too, and its moves are checked against the
// speed by the Planner. A failing algorithm is an outcome, not an exception: each
// check says what it saw.
#include <string>
#include <vector>

namespace swarmbench {

struct ContractCheck {
  std::string name;
  bool passed = false;
  std::string detail;
};

std::vector<ContractCheck> check_contract(const std::string& algorithm);
// The first of them alone.
ContractCheck check_parameters(const std::string& algorithm);

}  // namespace swarmbench
