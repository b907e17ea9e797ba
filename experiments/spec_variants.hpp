#pragma once
// A spec's variants: each [[algorithms]] table read into a grid of parameter values,
// every point validated by the algorithm, and the AlgorithmVariant at any point.
#include <cstddef>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "experiments/spec.hpp"
#include "experiments/spec_expansion.hpp"
#include "experiments/spec_toml.hpp"

namespace swarmbench::spec_detail {

// The variant at one point of an [[algorithms]] table's grid: the values the point sets
// (defaults implied) and a label naming those that vary.
AlgorithmVariant make_variant(const std::string& algorithm, const Assignment& a);

// Reads every [[algorithms]] table (at least one) into a block of variants, ids dense in
// table order. Each variant is built and checked against `min_budget` evaluations per
// robot; an error points at the line of the parameter it names (by its field, never by
// its words), else at the table. Refuses more than in.max_tasks() tasks over
// `conditions` before it validates a variant; `plugins`, the spec's, only for a hint.
std::vector<VariantBlock> read_variants(const SpecReader& in, const toml::table& root, int min_budget,
                                        std::size_t conditions, const std::vector<std::string>& plugins);

}  // namespace swarmbench::spec_detail
