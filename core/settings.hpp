#pragma once
// Settings declared once. Each settings struct (WorldConfig, StepProblemParams, the
// generator's ScenarioParams) has one table of descriptors: key, member, allowed range
// and meaning, its default being the struct's own initializer. Validation, the scenario
// file's [world] table, a spec's axes, the canonical text the spec hash covers, and
// `swarmbench settings` (docs/settings.md) all read these tables, so adding a setting
// is one line in its table plus its use (docs/architecture.md).
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "core/error.hpp"

namespace swarmbench {

// The allowed values [lo, hi], or (lo, hi] when lo_open.
struct SettingRange {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;
};

template <class S>
struct Setting {
  std::string_view key;                         // as files and specs write it: "robot_radius"
  std::variant<double S::*, int S::*> member;  // the field it sets
  // Its range, which may depend on the settings before it in the table ("(0, width/4]").
  SettingRange (*range)(const S&);
  std::string_view allowed;  // the range as the docs write it: "(0, width / 4]"
  std::string_view meaning;  // one line for the docs: "r, every robot's radius"

  bool integer() const { return std::holds_alternative<int S::*>(member); }
  double get(const S& s) const {
    return std::visit([&s](auto m) { return static_cast<double>(s.*m); }, member);
  }
  // An integer setting takes an integral value (callers check; see spec_settings).
  void set(S& s, double v) const {
    if (const auto* m = std::get_if<int S::*>(&member)) {
      s.**m = static_cast<int>(v);
    } else {
      s.*std::get<double S::*>(member) = v;
    }
  }
  double default_value() const { return get(S{}); }

  // Throws Error("<prefix><key>: <value> is out of range; allowed <range>").
  void validate(const S& s, std::string_view prefix) const {
    const SettingRange r = range(s);
    const std::string field = std::string(prefix) + std::string(key);
    if (r.lo_open) {
      require_in_open_closed(field, get(s), r.lo, r.hi);
    } else {
      require_in_range(field, get(s), r.lo, r.hi);
    }
  }
};

// Every setting of `table` validated in the table's order: the first bad one throws.
template <class S>
void validate_settings(const S& s, std::span<const Setting<S>> table, std::string_view prefix) {
  for (const Setting<S>& setting : table) setting.validate(s, prefix);
}

// The setting called `key`, or nullptr.
template <class S>
const Setting<S>* find_setting(std::span<const Setting<S>> table, std::string_view key) {
  for (const Setting<S>& setting : table) {
    if (setting.key == key) return &setting;
  }
  return nullptr;
}

}  // namespace swarmbench
