#pragma once
// The canonical form of a spec: the text its hash covers, so that a database made by
// another spec, or by code whose defaults changed, is refused. Its bytes are part of
// every stored database: a change of one character changes every hash.
#include <string>
#include <vector>

#include "experiments/spec.hpp"
#include "experiments/spec_expansion.hpp"

namespace swarmbench::spec_detail {

// Every setting of a condition, resolved (ExperimentSpec's Condition::canonical).
std::string condition_canonical(const Condition& c);

// A zip group's keys as the canonical form lists them: "robots obstacles".
std::string zip_text(const std::vector<std::string>& group);

// Canonical form 2 of a spec whose runs, master seed and expansion are read.
std::string spec_canonical(const ExperimentSpec& spec, const SpecExpansion& e);

}  // namespace swarmbench::spec_detail
