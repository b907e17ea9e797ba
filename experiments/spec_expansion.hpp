#pragma once
// The expanded spec, never materialised: the grid of conditions and one grid of
// variants per [[algorithms]] table (the SpecExpansion that ExperimentSpec holds).
#include <algorithm>
#include <cstddef>
#include <iterator>
#include <string>
#include <vector>

#include "experiments/spec_grid.hpp"

namespace swarmbench {
namespace spec_detail {

// One [[algorithms]] table: its grid of parameter values and the id of its first variant.
struct VariantBlock {
  std::string algorithm;
  Grid grid;
  std::vector<std::string> zips;  // each group as the canonical form writes it
  std::size_t first = 0;
};

}  // namespace spec_detail

struct SpecExpansion {
  spec_detail::Grid conditions;
  std::vector<std::string> condition_zips;  // each group as the canonical form writes it
  std::vector<spec_detail::VariantBlock> blocks;  // by `first`, ascending
  std::size_t variants = 0;
  int min_budget = 0;  // the smallest budget_per_robot of any condition

  // The block that variant v < variants belongs to.
  const spec_detail::VariantBlock& block_of(std::size_t v) const {
    const auto it = std::upper_bound(blocks.begin(), blocks.end(), v,
                                     [](std::size_t id, const spec_detail::VariantBlock& b) { return id < b.first; });
    return *std::prev(it);
  }
};

}  // namespace swarmbench
