#pragma once
// The settings a spec's [world] and [planner] tables may sweep: each key bound to the
// field of a Condition it sets and to the name that field's validation reports.
#include <functional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "experiments/spec.hpp"
#include "experiments/spec_grid.hpp"
#include "experiments/spec_toml.hpp"

namespace swarmbench::spec_detail {

// A setting of the world or the planner: how to apply it, and the field name its
// validation reports (so an error can point at the spec line that set it).
struct Setting {
  const char* key;    // the spec's key: "robots"
  const char* field;  // the field validation names: "scenario.robots"
  bool integer;
  std::function<void(Condition&, const Value&)> apply;
};

// [world]'s and [planner]'s settings, in the order they apply (a paper problem first,
// so a later key overrides a size it sets). Stable references.
const std::vector<Setting>& world_settings();
const std::vector<Setting>& planner_settings();

std::vector<std::string> keys_of(const std::vector<Setting>& settings);

// An integer setting's value as an int. Beyond int's range it saturates, which every
// integer setting's validation refuses (its error then gets the value as written back).
int saturated_int(double v);

// A [world] or [planner] table (or none) read into axes, in the settings' order, each
// value checked for its type: a finite number (an integer where the setting is one), a
// mode's name, a density in range. `prefix` is the table's field ("world.").
std::vector<Axis> read_axes(const SpecReader& in, const toml::table* t, const std::vector<Setting>& settings,
                            const std::string& prefix);

}  // namespace swarmbench::spec_detail
