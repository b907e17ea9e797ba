#include "experiments/spec_conditions.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include <fmt/format.h>

#include "core/error.hpp"
#include "experiments/spec_canonical.hpp"
#include "experiments/spec_settings.hpp"

namespace swarmbench::spec_detail {
namespace {

// True when validation saw another value than the spec wrote: an integer setting's
// value saturated to int's range.
bool saturated(const Value& v) { return !v.is_text && saturated_int(v.number) != v.number; }

// `e`, about the setting of `axis`, as the spec's field with the value as written.
Error as_written(const Error& e, const Axis& axis, const Value& v) {
  if (e.bad_value() == nullptr) return e.at(axis.field);
  const Error renamed = e.with_field(axis.field);
  return saturated(v) ? renamed.with_value(v.str()) : renamed;
}

}  // namespace

Condition make_condition(const Assignment& a, bool with_label, const SpecReader* in) {
  Condition c;
  std::string label;
  for (const auto& [axis, value] : a) {
    try {
      axis->setting->apply(c, *value);
    } catch (const Error& e) {
      if (in == nullptr) throw;
      // A saturated value is named as written, in the spec's field; any other error keeps
      // its own field after the spec's.
      in->fail(axis->where, saturated(*value) ? as_written(e, *axis, *value) : e.at(axis->field));
    }
    if (with_label && (axis->values.size() > 1 || axis->key == "paper_problem")) {
      label += fmt::format("{}{}={}", label.empty() ? "" : " ", axis->key == "paper_problem" ? "problem" : axis->key,
                           value->str());
    }
  }
  if (c.density) {
    c.scenario.world.width = 500.0 * std::sqrt(static_cast<double>(c.scenario.robots) / *c.density);
  }
  if (with_label) {
    c.label = label.empty() ? "default" : label;
    c.canonical = condition_canonical(c);
  }
  return c;
}

namespace {

// The axes of [world] then [planner], with their zip groups; refuses a density given
// with the width it sets.
Grid read_condition_grid(const SpecReader& in, const toml::table& world, const toml::table* planner,
                         std::vector<std::string>& zip_texts) {
  std::vector<Axis> axes = read_axes(in, &world, spec_world_settings(), "world.");
  auto zips = in.zips(world, axes, "world.");
  std::vector<Axis> paxes = read_axes(in, planner, spec_planner_settings(), "planner.");
  const auto pzips = planner != nullptr ? in.zips(*planner, paxes, "planner.") : decltype(zips){};
  axes.insert(axes.end(), std::make_move_iterator(paxes.begin()), std::make_move_iterator(paxes.end()));
  zips.insert(zips.end(), pzips.begin(), pzips.end());
  const auto density = std::find_if(axes.begin(), axes.end(), [](const Axis& a) { return a.key == "density"; });
  if (density != axes.end() && world.get("width") != nullptr) {
    in.fail(density->where, density->field, "cannot be combined with world.width, which it sets");
  }
  for (const auto& g : zips) zip_texts.push_back(zip_text(g));
  return Grid(std::move(axes), zips);
}

// Validates the condition at point `a`; an error points at the spec line that set the
// field it names, else at [world].
void validate_condition(const SpecReader& in, const toml::table& world, const Assignment& a, const Condition& c) {
  try {
    if (c.density) require_in_open_closed("world.density", *c.density, 0.0, 1e6);
    c.scenario.validate();
    c.episode.problem.validate();
  } catch (const Error& e) {
    for (const auto& [axis, value] : a) {
      if (e.field() == axis->setting->field) in.fail(axis->where, as_written(e, *axis, *value));
    }
    in.fail(world.source(), e.at("world"));
  }
}

}  // namespace

void read_conditions(const SpecReader& in, const toml::table& root, SpecExpansion& out) {
  const toml::node* wn = root.get("world");
  if (wn == nullptr) in.fail(root.source(), "world", "missing table [world]");
  if (!wn->is_table()) in.wrong_type(*wn, "world", "a table [world]");
  const toml::table& world = *wn->as_table();
  const toml::table* planner = root["planner"].as_table();
  if (root.get("planner") != nullptr && planner == nullptr) in.fail(*root.get("planner"), "planner", "expected a table");
  out.conditions = read_condition_grid(in, world, planner, out.condition_zips);
  const Grid& grid = out.conditions;
  if (grid.size() > in.max_tasks()) {
    in.fail(world.source(), "world", fmt::format("more than {} conditions; at most {} tasks in all", in.max_tasks(),
                                                 in.max_tasks()));
  }
  out.min_budget = std::numeric_limits<int>::max();
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const Assignment a = grid.point(i);
    const Condition c = make_condition(a, false, &in);
    validate_condition(in, world, a, c);
    out.min_budget = std::min(out.min_budget, c.episode.problem.budget_per_robot);
  }
}

}  // namespace swarmbench::spec_detail
