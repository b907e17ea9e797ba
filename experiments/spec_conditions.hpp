#pragma once
// A spec's conditions: the [world] and [planner] tables read into one grid, every point
// validated, and the Condition at any point.
#include <toml++/toml.h>

#include "experiments/spec.hpp"
#include "experiments/spec_expansion.hpp"
#include "experiments/spec_toml.hpp"

namespace swarmbench::spec_detail {

// The condition at one point: the defaults with the point's values applied in order,
// then a density's width (whatever the order of the settings). Validation builds it the
// same way, so what is validated is what runs. With a label, also its label and
// canonical text. Given `in`, a setting that cannot apply (an unknown paper problem)
// fails at its spec line; without, its Error propagates.
Condition make_condition(const Assignment& a, bool with_label, const SpecReader* in = nullptr);

// Reads [world] (required) and [planner] into out.conditions, out.condition_zips and
// out.min_budget. Every condition is validated, one at a time; an error points at the
// spec line that set the offending field (found by the field the Error names, never by
// its words), else at [world].
void read_conditions(const SpecReader& in, const toml::table& root, SpecExpansion& out);

}  // namespace swarmbench::spec_detail
