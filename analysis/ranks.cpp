#include "analysis/ranks.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include <fmt/format.h>

namespace swarmbench {
namespace {

// A run's world, across groups: (problem, n, m, v, run).
using BlockKey = std::tuple<int, int, int, double, int>;

BlockKey block_of(const RunSet& s, const RunRecord& r) {
  const ConditionInfo& c = s.conditions[r.condition];
  return {c.problem, c.robots, c.obstacles, c.speed, r.run};
}

bool same_stored_run(const RunRecord& a, const RunRecord& b) {
  return a.tpd == b.tpd && a.autd == b.autd && a.steps == b.steps && a.success == b.success &&
         a.box_blocked == b.box_blocked && a.box_swept == b.box_swept && a.robot_collisions == b.robot_collisions &&
         a.wall == b.wall && a.evaluations == b.evaluations && a.screens == b.screens;
}

using RunsByBlock = std::map<BlockKey, const RunRecord*>;

bool identical(const RunsByBlock& a, const RunsByBlock& b) {
  if (a.size() != b.size()) return false;
  for (const auto& [key, r] : a) {
    const auto it = b.find(key);
    if (it == b.end() || !same_stored_run(*r, *it->second)) return false;
  }
  return true;
}

// The treatments of `s` into `t` (labels, variants, groups, merged) and their runs by
// block, one column each.
std::vector<const RunsByBlock*> treatment_columns(const RunSet& s,
                                                  const std::map<std::size_t, std::map<std::size_t, RunsByBlock>>& runs,
                                                  const std::vector<std::string>& groups, RankTest& t) {
  std::vector<const RunsByBlock*> columns;
  for (const auto& [variant, by_group] : runs) {
    // Classes of identical groups, in group order.
    std::vector<std::vector<std::size_t>> classes;
    for (const auto& [g, rs] : by_group) {
      // References, not the bindings: clang 14 cannot capture structured bindings.
      const auto& variant_runs = by_group;
      const auto& these = rs;
      const auto same = std::find_if(classes.begin(), classes.end(),
                                     [&](const auto& c) { return identical(variant_runs.at(c.front()), these); });
      if (same == classes.end()) {
        classes.push_back({g});
      } else {
        same->push_back(g);
        ++t.merged;
      }
    }
    for (const auto& c : classes) {
      std::string label = s.variants[variant];
      std::vector<std::string> names;
      for (const std::size_t g : c) names.push_back(groups[g]);
      if (groups.size() > 1 && c.size() < groups.size()) {
        std::string joined;
        for (const std::string& n : names) joined += (joined.empty() ? "" : " = ") + n;
        label += " [" + joined + "]";
      }
      t.treatments.push_back(label);
      t.variant.push_back(variant);
      t.groups.push_back(std::move(names));
      columns.push_back(&by_group.at(c.front()));
    }
  }
  return columns;
}

// Per unit (blocks joined by shared world seeds) where every column ran, each column's
// mean ln(x + c) over the unit's blocks.
std::vector<std::vector<double>> unit_means(const std::vector<const RunsByBlock*>& columns, Metric metric) {
  std::map<BlockKey, std::vector<std::uint64_t>> seeds;
  for (const RunsByBlock* col : columns) {
    for (const auto& [key, r] : *col) seeds[key].push_back(r->world_seed);
  }
  std::vector<BlockKey> keys;
  std::vector<std::vector<std::uint64_t>> key_seeds;
  for (auto& [key, w] : seeds) {
    keys.push_back(key);
    key_seeds.push_back(std::move(w));
  }
  std::vector<std::vector<double>> complete;
  for (const auto& unit : units_of(key_seeds)) {
    std::vector<double> row;
    for (const RunsByBlock* col : columns) {
      double sum = 0.0;
      std::size_t count = 0;
      for (const std::size_t i : unit) {
        const auto it = col->find(keys[i]);
        if (it == col->end()) continue;
        sum += std::log(metric_value(*it->second, metric) + log_ratio_offset);
        ++count;
      }
      if (count == 0) break;
      row.push_back(sum / static_cast<double>(count));
    }
    if (row.size() == columns.size()) complete.push_back(std::move(row));
  }
  return complete;
}

}  // namespace

RankTest rank_treatments(const RunSet& s, Metric metric) {
  RankTest t;
  t.metric = metric;
  const std::vector<std::string> groups = s.groups();
  // runs[variant][group] by block
  std::map<std::size_t, std::map<std::size_t, RunsByBlock>> runs;
  for (const RunRecord& r : s.runs) {
    const auto g = static_cast<std::size_t>(
        std::find(groups.begin(), groups.end(), s.conditions[r.condition].group) - groups.begin());
    runs[r.variant][g][block_of(s, r)] = &r;
  }
  const std::vector<const RunsByBlock*> columns = treatment_columns(s, runs, groups, t);
  const std::vector<std::vector<double>> complete = unit_means(columns, metric);
  t.blocks = complete.size();
  if (columns.size() < 2 || complete.size() < 2) return t;
  t.friedman = stats::friedman(complete);
  t.critical_difference = stats::nemenyi_critical_difference(static_cast<int>(columns.size()), complete.size());
  return t;
}

}  // namespace swarmbench
