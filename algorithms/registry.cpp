#include "algorithms/registry.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "algorithms/baselines.hpp"
#include "core/error.hpp"

namespace swarmbench {
namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

const std::vector<AlgorithmInfo>& algorithms() {
  static const std::vector<AlgorithmInfo> all{
      {"greedy", "heads straight at the predicted goal (x = 0); no search",
       [] { return std::make_unique<GreedyOptimizer>(); }, false},
      {"random", "uniform random search in the box at the full budget",
       [] { return std::make_unique<RandomSearch>(); }, false},
      {"oracle", "ideal pursuer: straight at the true goal, obstacles and teammates ignored",
       [] { return std::make_unique<GreedyOptimizer>(); }, true},
  };
  return all;
}

const AlgorithmInfo& find_algorithm(const std::string& name) {
  const auto& all = algorithms();
  for (const auto& a : all) {
    if (a.name == name) return a;
  }
  const auto closest = std::min_element(all.begin(), all.end(), [&](const auto& x, const auto& y) {
    return edit_distance(name, x.name) < edit_distance(name, y.name);
  });
  std::string known;
  for (const auto& a : all) known += (known.empty() ? "" : ", ") + a.name;
  throw Error(fmt::format("--algorithm: unknown '{}'; did you mean '{}'? known: {}", name,
                          closest->name, known));
}

}  // namespace swarmbench
