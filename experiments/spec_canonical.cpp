#include "experiments/spec_canonical.hpp"

#include <fmt/format.h>

#include "algorithms/registry.hpp"
#include "core/world.hpp"
#include "experiments/spec_settings.hpp"
#include "scenarios/paper_problems.hpp"

namespace swarmbench::spec_detail {

namespace {

// Settings added since canonical form 2, each written where it differs from its default
// (so a stored experiment's text, and its hash, stay as they were).
std::string added_settings(const Condition& c, const std::vector<SpecSetting>& settings) {
  // The defaults' texts, written once per table rather than once per condition.
  static const auto default_texts = [](const std::vector<SpecSetting>& table) {
    const Condition defaults;
    std::vector<std::string> texts;
    for (const SpecSetting& setting : table) texts.push_back(setting.form2 ? "" : setting.value_text(defaults));
    return texts;
  };
  static const std::vector<std::string> world = default_texts(spec_world_settings());
  static const std::vector<std::string> planner = default_texts(spec_planner_settings());
  const std::vector<std::string>& defaults = &settings == &spec_world_settings() ? world : planner;
  std::string s;
  for (std::size_t k = 0; k < settings.size(); ++k) {
    if (settings[k].form2) continue;
    const std::string v = settings[k].value_text(c);
    if (v != defaults[k]) s += fmt::format(" {}={}", settings[k].key, v);
  }
  return s;
}

}  // namespace

// Form 2's text, fixed; tests/test_spec_settings.cpp checks that it sees every setting.
std::string condition_canonical(const Condition& c) {
  const ScenarioParams& s = c.scenario;
  const WorldConfig& w = s.world;
  const StepProblemParams& p = c.episode.problem;
  const std::string world = fmt::format(
      "problem={} robots={} obstacles={} density={} width={} robot_radius={} speed={} horizon={} sensing_range={} "
      "box_side=[{},{}] box_speed_max_per_v={} goal_speed_max_per_v={} placement_border={} "
      "min_start_goal_distance={} min_start_spacing_per_r={} max_tries={}",
      // Unset is written 0, as before density was optional: the shipped specs' hashes stay.
      c.problem, s.robots, s.obstacles, c.density.value_or(0.0), w.width, w.robot_radius, w.robot_speed, w.horizon,
      w.sensing_range, s.box_side_min, s.box_side_max, s.box_speed_max_per_v, s.goal_speed_max_per_v,
      s.placement_border, s.min_start_goal_distance, s.min_start_spacing_per_r, s.max_tries);
  const std::string planner = fmt::format(
      "mode={} budget_per_robot={} margin={} hard_penalty={} soft_penalty_per_v={} revisit_radius_per_v={} memory={} "
      "screen_cost={}",
      c.episode.mode == PlanningMode::centralized ? "centralized" : "decentralized", p.budget_per_robot, p.margin,
      p.hard_penalty, p.soft_penalty_per_v, p.revisit_radius_per_v, p.memory, p.screen_cost);
  return world + added_settings(c, spec_world_settings()) + " | " + planner +
         added_settings(c, spec_planner_settings());
}

std::string zip_text(const std::vector<std::string>& group) {
  std::string s;
  for (const auto& k : group) s += (s.empty() ? "" : " ") + k;
  return s;
}

namespace {

// An axis's values, a paper problem with the sizes it stands for.
std::string values_canonical(const Axis& a) {
  std::string s;
  for (const Value& v : a.values) {
    s += (s.empty() ? "" : ", ") + v.str();
    if (a.key == "paper_problem") {
      const ScenarioParams p = paper_problem(static_cast<int>(v.number));
      s += fmt::format(" (robots={} obstacles={} speed={})", p.robots, p.obstacles, p.world.robot_speed);
    }
  }
  return s;
}

}  // namespace

// Canonical form 2: the world rules' version, the defaults resolved, then the axes as
// given, in the order they apply. It determines every condition, variant and task id,
// costs O(axes) to write, and is what the hash covers. A variant's single values fold
// into its resolved parameters, so spelling out a default does not change the hash.
std::string spec_canonical(const ExperimentSpec& spec, const SpecExpansion& e) {
  std::string s = fmt::format("swarmbench-spec 2\nworld-rules {}\nruns={}\nmaster_seed={}\nconditions: {}\n",
                              world_rules_version, spec.runs, spec.master_seed, condition_canonical(Condition{}));
  auto grid_lines = [&s](const Grid& g, bool fold_single) {
    for (const Axis& a : g.axes()) {
      if (!fold_single || a.values.size() > 1) s += fmt::format("  axis {}: {}\n", a.key, values_canonical(a));
    }
  };
  grid_lines(e.conditions, false);
  for (const std::string& zip : e.condition_zips) s += "  zip " + zip + "\n";
  for (const VariantBlock& b : e.blocks) {
    ParamValues single;
    for (const Axis& a : b.grid.axes()) {
      if (a.values.size() == 1) single[a.key] = a.values.front().number;
    }
    s += "variants " + b.algorithm;
    for (const auto& [name, value] : resolved_params(b.algorithm, single)) s += fmt::format(" {}={}", name, value);
    s += "\n";
    grid_lines(b.grid, true);
    for (const std::string& zip : b.zips) s += "  zip " + zip + "\n";
  }
  // After everything form 2 had, and only when on: a spec without it keeps its hash.
  if (spec.convergence_every > 0) s += fmt::format("record convergence_every={}\n", spec.convergence_every);
  if (spec.numerics != Numerics::v1) s += fmt::format("numerics {}\n", static_cast<int>(spec.numerics));
  return s;
}

}  // namespace swarmbench::spec_detail
