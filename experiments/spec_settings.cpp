#include "experiments/spec_settings.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <span>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"
#include "scenarios/paper_problems.hpp"

namespace swarmbench::spec_detail {

int saturated_int(double v) {
  if (v >= static_cast<double>(std::numeric_limits<int>::max())) return std::numeric_limits<int>::max();
  if (v <= static_cast<double>(std::numeric_limits<int>::min())) return std::numeric_limits<int>::min();
  return static_cast<int>(v);
}

namespace {

// Canonical form 2's keys, in the order their axes apply. This list is frozen: the task
// ids and hashes of every stored experiment follow it. Settings added since come after
// it, in their tables' order.
const char* const form2_world_keys[] = {
    "paper_problem", "robots", "obstacles", "speed", "horizon", "width", "density", "robot_radius", "sensing_range",
    "box_side_min", "box_side_max", "box_speed_max_per_v", "goal_speed_max_per_v", "placement_border",
    "min_start_goal_distance", "min_start_spacing_per_r", "max_tries"};
const char* const form2_planner_keys[] = {"mode",          "budget_per_robot",     "margin", "hard_penalty",
                                          "soft_penalty_per_v", "revisit_radius_per_v", "memory", "screen_cost"};

std::string number_text(double v) { return fmt::format("{}", v); }

// A settings table's entry as a spec setting; `part` picks its struct out of a Condition.
template <class S, class Part>
SpecSetting bound(const Setting<S>& s, const std::string& table, const std::string& key, const std::string& prefix,
                  Part part) {
  SpecSetting b;
  b.key = key;
  b.field = prefix + std::string(s.key);
  b.integer = s.integer();
  b.apply = [&s, part](Condition& c, const Value& v) {
    s.set(part(c), s.integer() ? saturated_int(v.number) : v.number);
  };
  b.value_text = [&s, part](const Condition& c) { return number_text(s.get(part(c))); };
  b.info = {table, key, number_text(s.default_value()), std::string(s.allowed), std::string(s.meaning)};
  return b;
}

// `settings` in form 2's order, then the rest in theirs; throws if a form-2 key is gone.
std::vector<SpecSetting> in_form2_order(std::vector<SpecSetting> settings, std::span<const char* const> form2) {
  std::vector<SpecSetting> ordered;
  for (const char* key : form2) {
    auto it = std::find_if(settings.begin(), settings.end(), [key](const SpecSetting& s) { return s.key == key; });
    if (it == settings.end()) throw std::logic_error(fmt::format("spec setting '{}' of canonical form 2 is gone", key));
    it->form2 = true;
    ordered.push_back(std::move(*it));
    settings.erase(it);
  }
  ordered.insert(ordered.end(), std::make_move_iterator(settings.begin()), std::make_move_iterator(settings.end()));
  return ordered;
}

// One of the spec's own settings, which validation names `field`.
SpecSetting own_setting(const std::string& field, SettingInfo info) {
  SpecSetting s;
  s.key = info.key;
  s.field = field;
  s.info = std::move(info);
  return s;
}

// The spec's own: a paper problem (sizes by formula, and the seeds' problem id) and a
// density (which sets the width); the rest come from the settings tables.
std::vector<SpecSetting> make_world_settings() {
  std::vector<SpecSetting> s;
  SpecSetting problem = own_setting(
      "problem", {"world", "paper_problem", "none", fmt::format("[1, {}]", paper_problem_count),
                  "one of the paper's problems: sets robots, obstacles and speed by its formula, and is the seeds' "
                  "problem id; explicit keys override what it sets"});
  problem.integer = true;
  problem.apply = [](Condition& c, const Value& v) {
    c.problem = saturated_int(v.number);
    const ScenarioParams p = paper_problem(c.problem);
    c.scenario.robots = p.robots;
    c.scenario.obstacles = p.obstacles;
    c.scenario.world.robot_speed = p.world.robot_speed;
  };
  problem.value_text = [](const Condition& c) { return fmt::format("{}", c.problem); };
  s.push_back(std::move(problem));
  SpecSetting density = own_setting("world.density", {"world", "density", "unset", "(0, 1e6]",
                                                      "robots per 500 x 500: sets width = 500 sqrt(robots / density); "
                                                      "not with width"});
  density.apply = [](Condition& c, const Value& v) { c.density = v.number; };
  density.value_text = [](const Condition& c) { return number_text(c.density.value_or(0.0)); };
  s.push_back(std::move(density));
  for (const auto& setting : scenario_settings()) {
    s.push_back(
        bound(setting, "world", std::string(setting.key), "scenario.", [](auto& c) -> auto& { return c.scenario; }));
  }
  for (const auto& setting : world_settings()) {
    // The spec calls v `speed` (form 2's key); the scenario file calls it robot_speed.
    const std::string key = setting.key == "robot_speed" ? "speed" : std::string(setting.key);
    s.push_back(bound(setting, "world", key, "world.", [](auto& c) -> auto& { return c.scenario.world; }));
  }
  return in_form2_order(std::move(s), form2_world_keys);
}

std::vector<SpecSetting> make_planner_settings() {
  std::vector<SpecSetting> s;
  SpecSetting mode = own_setting("planner.mode", {"planner", "mode", "centralized", "centralized, decentralized",
                                                  "one problem for the team, or one 1-D problem per robot in index "
                                                  "order"});
  mode.text = true;
  mode.apply = [](Condition& c, const Value& v) {
    c.episode.mode = v.text == "decentralized" ? PlanningMode::decentralized : PlanningMode::centralized;
  };
  mode.value_text = [](const Condition& c) {
    return std::string(c.episode.mode == PlanningMode::centralized ? "centralized" : "decentralized");
  };
  s.push_back(std::move(mode));
  for (const auto& setting : step_problem_settings()) {
    s.push_back(bound(setting, "planner", std::string(setting.key), "problem.",
                      [](auto& c) -> auto& { return c.episode.problem; }));
  }
  return in_form2_order(std::move(s), form2_planner_keys);
}

}  // namespace

const std::vector<SpecSetting>& spec_world_settings() {
  static const std::vector<SpecSetting> s = make_world_settings();
  return s;
}

const std::vector<SpecSetting>& spec_planner_settings() {
  static const std::vector<SpecSetting> s = make_planner_settings();
  return s;
}

std::vector<std::string> keys_of(const std::vector<SpecSetting>& settings) {
  std::vector<std::string> keys;
  for (const auto& s : settings) keys.push_back(s.key);
  return keys;
}

namespace {

// Refuses a value that its setting cannot take whatever the other settings are.
void check_value(const SpecReader& in, const Axis& a, const SpecSetting& s, const Value& v) {
  const std::string& field = a.field;
  if (s.text) {
    if (!v.is_text || (v.text != "centralized" && v.text != "decentralized")) {
      in.fail(a.where, Error(BadValue{field, v.str(), "centralized, decentralized", "'{value}' is not allowed; allowed {allowed}"}));
    }
  } else if (s.key == "density" && !(v.number > 0.0 && v.number <= 1e6)) {
    // Checked here too, not only by validation: nan or inf must not read "not finite"
    // without the range, and 0 must not pass for unset.
    in.fail(a.where, Error(out_of_range(field, v.str(), "(0, 1000000]")));
  } else if (v.is_text || !std::isfinite(v.number)) {
    in.fail(a.where, Error(BadValue{field, v.str(), "a finite number", "'{value}' is not a finite number"}));
  } else if (s.integer && v.number != std::floor(v.number)) {
    in.fail(a.where, Error(BadValue{field, fmt::format("{}", v.number), "an integer", "{value} is not an integer"}));
  }
}

}  // namespace

std::vector<Axis> read_axes(const SpecReader& in, const toml::table* t, const std::vector<SpecSetting>& settings,
                            const std::string& prefix) {
  std::vector<Axis> axes;
  if (t == nullptr) return axes;
  for (const SpecSetting& s : settings) {
    const toml::node* n = t->get(s.key);
    if (n == nullptr) continue;
    const bool is_mode = s.text;
    auto check_type = [&](const toml::node& e) {
      if (is_mode ? !e.is_string() : !e.is_number()) {
        in.wrong_type(e, prefix + s.key, is_mode ? "a string, centralized or decentralized" : "a number");
      }
    };
    long lo = 0;
    long hi = 0;
    if (const toml::array* list = n->as_array()) {
      for (const auto& e : *list) check_type(e);
    } else if (!n->is_table() && !(!is_mode && n->is_string() && integer_range(n->value_or(std::string{}), lo, hi))) {
      check_type(*n);
    }
    Axis a = in.axis(s.key, *n, prefix + s.key);
    a.setting = &s;
    for (const Value& v : a.values) check_value(in, a, s, v);
    axes.push_back(std::move(a));
  }
  return axes;
}

}  // namespace swarmbench::spec_detail

namespace swarmbench {

std::vector<SettingInfo> spec_settings_reference() {
  std::vector<SettingInfo> out;
  for (const auto* table : {&spec_detail::spec_world_settings(), &spec_detail::spec_planner_settings()}) {
    for (const auto& s : *table) out.push_back(s.info);
  }
  return out;
}

}  // namespace swarmbench
