#include "experiments/spec_settings.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/error.hpp"
#include "scenarios/paper_problems.hpp"

namespace swarmbench::spec_detail {

int saturated_int(double v) {
  if (v >= static_cast<double>(std::numeric_limits<int>::max())) return std::numeric_limits<int>::max();
  if (v <= static_cast<double>(std::numeric_limits<int>::min())) return std::numeric_limits<int>::min();
  return static_cast<int>(v);
}

// One line per setting: the table is the list, so its length is that of the settings.
const std::vector<Setting>& world_settings() {
  static const std::vector<Setting> s{
      {"paper_problem", "problem", true, [](Condition& c, const Value& v) {
         c.problem = saturated_int(v.number);
         const ScenarioParams p = paper_problem(c.problem);
         c.scenario.robots = p.robots;
         c.scenario.obstacles = p.obstacles;
         c.scenario.world.robot_speed = p.world.robot_speed;
       }},
      {"robots", "scenario.robots", true, [](Condition& c, const Value& v) { c.scenario.robots = saturated_int(v.number); }},
      {"obstacles", "scenario.obstacles", true, [](Condition& c, const Value& v) { c.scenario.obstacles = saturated_int(v.number); }},
      {"speed", "world.robot_speed", false, [](Condition& c, const Value& v) { c.scenario.world.robot_speed = v.number; }},
      {"horizon", "world.horizon", true, [](Condition& c, const Value& v) { c.scenario.world.horizon = saturated_int(v.number); }},
      {"width", "world.width", false, [](Condition& c, const Value& v) { c.scenario.world.width = v.number; }},
      {"density", "world.density", false, [](Condition& c, const Value& v) { c.density = v.number; }},
      {"robot_radius", "world.robot_radius", false, [](Condition& c, const Value& v) { c.scenario.world.robot_radius = v.number; }},
      {"sensing_range", "world.sensing_range", false, [](Condition& c, const Value& v) { c.scenario.world.sensing_range = v.number; }},
      {"box_side_min", "scenario.box_side_min", false, [](Condition& c, const Value& v) { c.scenario.box_side_min = v.number; }},
      {"box_side_max", "scenario.box_side_max", false, [](Condition& c, const Value& v) { c.scenario.box_side_max = v.number; }},
      {"box_speed_max_per_v", "scenario.box_speed_max_per_v", false, [](Condition& c, const Value& v) { c.scenario.box_speed_max_per_v = v.number; }},
      {"goal_speed_max_per_v", "scenario.goal_speed_max_per_v", false, [](Condition& c, const Value& v) { c.scenario.goal_speed_max_per_v = v.number; }},
      {"placement_border", "scenario.placement_border", false, [](Condition& c, const Value& v) { c.scenario.placement_border = v.number; }},
      {"min_start_goal_distance", "scenario.min_start_goal_distance", false, [](Condition& c, const Value& v) { c.scenario.min_start_goal_distance = v.number; }},
      {"min_start_spacing_per_r", "scenario.min_start_spacing_per_r", false, [](Condition& c, const Value& v) { c.scenario.min_start_spacing_per_r = v.number; }},
      {"max_tries", "scenario.max_tries", true, [](Condition& c, const Value& v) { c.scenario.max_tries = saturated_int(v.number); }},
  };
  return s;
}

const std::vector<Setting>& planner_settings() {
  static const std::vector<Setting> s{
      {"mode", "planner.mode", false, [](Condition& c, const Value& v) {
         c.episode.mode = v.text == "decentralized" ? PlanningMode::decentralized : PlanningMode::centralized;
       }},
      {"budget_per_robot", "problem.budget_per_robot", true, [](Condition& c, const Value& v) { c.episode.problem.budget_per_robot = saturated_int(v.number); }},
      {"margin", "problem.margin", false, [](Condition& c, const Value& v) { c.episode.problem.margin = v.number; }},
      {"hard_penalty", "problem.hard_penalty", false, [](Condition& c, const Value& v) { c.episode.problem.hard_penalty = v.number; }},
      {"soft_penalty_per_v", "problem.soft_penalty_per_v", false, [](Condition& c, const Value& v) { c.episode.problem.soft_penalty_per_v = v.number; }},
      {"revisit_radius_per_v", "problem.revisit_radius_per_v", false, [](Condition& c, const Value& v) { c.episode.problem.revisit_radius_per_v = v.number; }},
      {"memory", "problem.memory", true, [](Condition& c, const Value& v) { c.episode.problem.memory = saturated_int(v.number); }},
      {"screen_cost", "problem.screen_cost", false, [](Condition& c, const Value& v) { c.episode.problem.screen_cost = v.number; }},
  };
  return s;
}

std::vector<std::string> keys_of(const std::vector<Setting>& settings) {
  std::vector<std::string> keys;
  for (const auto& s : settings) keys.emplace_back(s.key);
  return keys;
}

namespace {

// Refuses a value that its setting cannot take whatever the other settings are.
void check_value(const SpecReader& in, const Axis& a, const Setting& s, const Value& v) {
  const std::string& field = a.field;
  if (std::string(s.key) == "mode") {
    if (!v.is_text || (v.text != "centralized" && v.text != "decentralized")) {
      in.fail(a.where, Error(BadValue{field, v.str(), "centralized, decentralized", "'{value}' is not allowed; allowed {allowed}"}));
    }
  } else if (std::string(s.key) == "density" && !(v.number > 0.0 && v.number <= 1e6)) {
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

std::vector<Axis> read_axes(const SpecReader& in, const toml::table* t, const std::vector<Setting>& settings,
                            const std::string& prefix) {
  std::vector<Axis> axes;
  if (t == nullptr) return axes;
  for (const Setting& s : settings) {
    const toml::node* n = t->get(s.key);
    if (n == nullptr) continue;
    const bool is_mode = std::string(s.key) == "mode";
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
