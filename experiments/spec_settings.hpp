#pragma once
// The settings a spec's [world] and [planner] tables may sweep, bound to the fields of a
// Condition. They come from the settings tables (core/settings.hpp: world_settings(),
// scenario_settings(), step_problem_settings()), plus three of the spec's own:
// paper_problem, density and mode.
#include <functional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "experiments/spec.hpp"
#include "experiments/spec_grid.hpp"
#include "experiments/spec_toml.hpp"

namespace swarmbench::spec_detail {

struct SpecSetting {
  std::string key;    // the spec's key: "robots"
  std::string field;  // the field validation names: "scenario.robots"
  bool integer = false;
  bool text = false;  // a word (mode), not a number
  // In canonical form 2 as it was written (condition_canonical's fixed text); settings
  // added since are written after it, and only where they differ from their default.
  bool form2 = false;
  std::function<void(Condition&, const Value&)> apply;
  std::function<std::string(const Condition&)> value_text;  // as the canonical text writes it
  SettingInfo info;                                         // for `swarmbench settings`
};

// [world]'s and [planner]'s settings, in the order they apply (a paper problem first,
// so a later key overrides a size it sets). Stable references.
const std::vector<SpecSetting>& spec_world_settings();
const std::vector<SpecSetting>& spec_planner_settings();

std::vector<std::string> keys_of(const std::vector<SpecSetting>& settings);

// An integer setting's value as an int. Beyond int's range it saturates, which every
// integer setting's validation refuses (its error then gets the value as written back).
int saturated_int(double v);

// A [world] or [planner] table (or none) read into axes, in the settings' order, each
// value checked for its type: a finite number (an integer where the setting is one), a
// mode's name, a density in range. `prefix` is the table's field ("world.").
std::vector<Axis> read_axes(const SpecReader& in, const toml::table* t, const std::vector<SpecSetting>& settings,
                            const std::string& prefix);

}  // namespace swarmbench::spec_detail
