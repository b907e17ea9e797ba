#include "experiments/spec.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <charconv>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "algorithms/plugin_loader.hpp"
#include "algorithms/registry.hpp"
#include "core/error.hpp"
#include "core/random.hpp"
#include "core/world.hpp"
#include "experiments/shipped_specs.hpp"
#include "scenarios/paper_problems.hpp"
#include "scenarios/toml_text.hpp"

namespace swarmbench {
namespace {

// One value of a swept setting: a number or a word.
struct Value {
  double number = 0.0;
  std::string text;
  bool is_text = false;
  std::string str() const { return is_text ? text : fmt::format("{}", number); }
};

struct Setting;

// A setting with its alternatives and where the spec gave it.
struct Axis {
  std::string key;
  std::string field;  // "world.robots", "algorithms[0].params.alpha"
  std::vector<Value> values;
  toml::source_region where;
  const Setting* setting = nullptr;  // a world or planner axis: how to apply it
};

// "a..b" with integers a and b (spaces allowed around them).
bool integer_range(const std::string& text, long& lo, long& hi) {
  const auto dots = text.find("..");
  if (dots == std::string::npos) return false;
  auto whole_integer = [](std::string_view s, long& out) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return !s.empty() && ec == std::errc() && end == s.data() + s.size();
  };
  return whole_integer(std::string_view(text).substr(0, dots), lo) &&
         whole_integer(std::string_view(text).substr(dots + 2), hi);
}

class Reader {
 public:
  Reader(std::string source, std::size_t max_tasks) : source_(std::move(source)), max_tasks_(max_tasks) {}

  std::size_t max_tasks() const { return max_tasks_; }
  const std::string& source() const { return source_; }

  [[noreturn]] void fail(const toml::source_region& at, const std::string& field, const std::string& what) const {
    throw Error(fmt::format("spec {}:{}:{}: {}: {}", source_, at.begin.line, at.begin.column, field, what));
  }
  [[noreturn]] void fail(const toml::node& at, const std::string& field, const std::string& what) const {
    fail(at.source(), field, what);
  }

  // "expected <what>, found <type>": the key is there, its value of another type.
  [[noreturn]] void wrong_type(const toml::node& n, const std::string& field, const std::string& what) const {
    fail(n, field, fmt::format("expected {}, found {}", what, toml_type_name(n)));
  }

  Value scalar(const toml::node& n, const std::string& field) const {
    if (const auto* f = n.as_floating_point()) return {f->get(), "", false};
    if (const auto* i = n.as_integer()) return {static_cast<double>(i->get()), "", false};
    if (const auto* s = n.as_string()) return {0.0, s->get(), true};
    if (const auto* b = n.as_boolean()) return {b->get() ? 1.0 : 0.0, "", false};
    fail(n, field, "expected a number, a word, a list or a range");
  }

  // A value, a non-empty list, a range table {from, to, step} or an integer range "a..b".
  Axis axis(const std::string& key, const toml::node& n, const std::string& field) const {
    Axis a{key, field, {}, n.source()};
    const std::string text = n.value_or(std::string{});
    long lo = 0;
    long hi = 0;
    if (const auto* arr = n.as_array()) {
      if (arr->empty()) fail(n, field, "empty list; give at least one value");
      for (const auto& e : *arr) a.values.push_back(scalar(e, field));
    } else if (const auto* t = n.as_table()) {
      const double from = number(*t, "from", field);
      const double to = number(*t, "to", field);
      const double step = number(*t, "step", field);
      if (!(step > 0) || !(to >= from) || !((to - from) / step < 100000)) {
        fail(n, field, "range needs from <= to, step > 0 and at most 100000 values");
      }
      for (long k = 0;; ++k) {
        const double v = from + static_cast<double>(k) * step;
        if (v > to + 1e-9 * step) break;
        a.values.push_back({v, "", false});
      }
    } else if (n.is_string() && integer_range(text, lo, hi)) {
      // hi - lo in unsigned arithmetic: a..b may span more than long's range.
      if (hi < lo || static_cast<unsigned long>(hi) - static_cast<unsigned long>(lo) >= 100000UL) {
        fail(n, field, "range \"a..b\" needs a <= b and at most 100000 values");
      }
      for (long v = lo; v <= hi; ++v) a.values.push_back({static_cast<double>(v), "", false});
    } else {
      a.values.push_back(scalar(n, field));
    }
    return a;
  }

  double number(const toml::table& t, const std::string& key, const std::string& field) const {
    const toml::node* n = t.get(key);
    if (n == nullptr) fail(t.source(), field + "." + key, "missing");
    if (!n->is_number()) wrong_type(*n, field + "." + key, "a finite number");
    const Value v = scalar(*n, field + "." + key);
    if (!std::isfinite(v.number)) fail(*n, field + "." + key, "expected a finite number");
    return v.number;
  }

  // Zip groups: lists of keys (among `axes`) whose lists vary together.
  std::vector<std::vector<std::string>> zips(const toml::table& t, const std::vector<Axis>& axes,
                                             const std::string& prefix) const {
    std::vector<std::vector<std::string>> groups;
    const toml::node* z = t.get("zip");
    if (z == nullptr) return groups;
    const toml::array* outer = z->as_array();
    if (outer == nullptr) fail(*z, prefix + "zip", "expected a list of lists of keys, e.g. [[\"robots\", \"obstacles\"]]");
    std::vector<std::string> used;
    for (const auto& g : *outer) {
      const toml::array* inner = g.as_array();
      if (inner == nullptr || inner->size() < 2) fail(g, prefix + "zip", "each group lists at least two keys");
      std::vector<std::string> group;
      std::size_t length = 0;
      for (const auto& k : *inner) {
        const auto key = k.value<std::string>();
        const auto axis = std::find_if(axes.begin(), axes.end(), [&](const Axis& a) { return key && a.key == *key; });
        if (!key || axis == axes.end()) fail(k, prefix + "zip", "names a key that this table does not set");
        if (std::find(used.begin(), used.end(), *key) != used.end()) fail(k, prefix + "zip", *key + " is in two groups");
        if (length != 0 && axis->values.size() != length) {
          fail(k, prefix + "zip", fmt::format("lists of one group must be as long as each other ({} has {}, not {})",
                                              *key, axis->values.size(), length));
        }
        length = axis->values.size();
        group.push_back(*key);
        used.push_back(*key);
      }
      groups.push_back(group);
    }
    return groups;
  }

 private:
  std::string source_;
  std::size_t max_tasks_;
};

// One point of a grid: the value of each axis, zipped groups together, in the order
// the axes are applied.
using Assignment = std::vector<std::pair<const Axis*, const Value*>>;

// The Cartesian product over axes, zipped groups counting as one axis, the first varying
// slowest. It is never built: point i decodes in mixed radix, so a sweep costs memory for
// its axes only and any point is a pure function of (axes, i).
class Grid {
 public:
  Grid() = default;
  Grid(std::vector<Axis> axes, const std::vector<std::vector<std::string>>& zips) : axes_(std::move(axes)) {
    std::vector<bool> placed(axes_.size(), false);
    for (std::size_t a = 0; a < axes_.size(); ++a) {
      if (placed[a]) continue;
      std::vector<std::size_t> joint{a};
      for (const auto& g : zips) {
        if (std::find(g.begin(), g.end(), axes_[a].key) == g.end()) continue;
        joint.clear();
        for (std::size_t b = 0; b < axes_.size(); ++b) {
          if (std::find(g.begin(), g.end(), axes_[b].key) != g.end()) joint.push_back(b);
        }
      }
      for (const std::size_t j : joint) placed[j] = true;
      const std::size_t length = axes_[joint.front()].values.size();
      size_ = size_ > std::numeric_limits<std::size_t>::max() / length ? std::numeric_limits<std::size_t>::max()
                                                                        : size_ * length;
      joints_.push_back(std::move(joint));
    }
  }

  // The number of points, saturated at SIZE_MAX (a spec refuses far fewer).
  std::size_t size() const { return size_; }
  const std::vector<Axis>& axes() const { return axes_; }

  Assignment point(std::size_t i) const {
    std::vector<std::size_t> index(joints_.size());
    for (std::size_t j = joints_.size(); j-- > 0;) {
      const std::size_t length = axes_[joints_[j].front()].values.size();
      index[j] = i % length;
      i /= length;
    }
    Assignment out;
    out.reserve(axes_.size());
    for (std::size_t j = 0; j < joints_.size(); ++j) {
      for (const std::size_t a : joints_[j]) out.emplace_back(&axes_[a], &axes_[a].values[index[j]]);
    }
    return out;
  }

 private:
  std::vector<Axis> axes_;
  std::vector<std::vector<std::size_t>> joints_;
  std::size_t size_ = 1;
};

// One [[algorithms]] table: its grid of parameter values and the id of its first variant.
struct VariantBlock {
  std::string algorithm;
  Grid grid;
  std::vector<std::string> zips;
  std::size_t first = 0;
};

}  // namespace

// The expanded spec, never materialised: its grids and where each [[algorithms]]
// table's variants start.
struct SpecExpansion {
  Grid conditions;
  std::vector<std::string> condition_zips;
  std::vector<VariantBlock> blocks;
  std::size_t variants = 0;
  int min_budget = 0;

  const VariantBlock& block_of(std::size_t v) const {
    const auto it = std::upper_bound(blocks.begin(), blocks.end(), v,
                                     [](std::size_t id, const VariantBlock& b) { return id < b.first; });
    return *std::prev(it);
  }
};

namespace {

// An integer setting's value as an int. Beyond int's range it saturates, which every
// integer setting's validation refuses; with_written_value() then restores the value as
// written in the message.
int saturated_int(double v) {
  if (v >= static_cast<double>(std::numeric_limits<int>::max())) return std::numeric_limits<int>::max();
  if (v <= static_cast<double>(std::numeric_limits<int>::min())) return std::numeric_limits<int>::min();
  return static_cast<int>(v);
}

// "<n> is out of range; ..." with n as the spec wrote it, not as saturated.
std::string with_written_value(const std::string& msg, const Value& v) {
  const auto at = msg.find(" is out of range");
  if (at == std::string::npos || v.is_text || saturated_int(v.number) == v.number) return msg;
  return v.str() + msg.substr(at);
}

// A setting of the world or the planner: how to apply it, and the field name its
// validation reports (so an error can point at the spec line that set it).
struct Setting {
  const char* key;
  const char* field;
  bool integer;
  std::function<void(Condition&, const Value&)> apply;
};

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

// Reads a [world] or [planner] table into axes, in the settings' order.
std::vector<Axis> read_axes(const Reader& in, const toml::table* t, const std::vector<Setting>& settings,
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
    for (const Value& v : a.values) {
      const std::string field = prefix + s.key;
      if (std::string(s.key) == "mode") {
        if (!v.is_text || (v.text != "centralized" && v.text != "decentralized")) {
          in.fail(a.where, field, fmt::format("'{}' is not allowed; allowed centralized, decentralized", v.str()));
        }
      } else if (std::string(s.key) == "density" && !(v.number > 0.0 && v.number <= 1e6)) {
        // Checked here too, not only by validation: nan or inf must not read "not finite"
        // without the range, and 0 must not pass for unset.
        in.fail(a.where, field, fmt::format("{} is out of range; allowed (0, 1000000]", v.str()));
      } else if (v.is_text || !std::isfinite(v.number)) {
        in.fail(a.where, field, fmt::format("'{}' is not a finite number", v.str()));
      } else if (s.integer && v.number != std::floor(v.number)) {
        in.fail(a.where, field, fmt::format("{} is not an integer", v.number));
      }
    }
    axes.push_back(std::move(a));
  }
  return axes;
}

std::string condition_canonical(const Condition& c) {
  const ScenarioParams& s = c.scenario;
  const WorldConfig& w = s.world;
  const StepProblemParams& p = c.episode.problem;
  return fmt::format(
      "problem={} robots={} obstacles={} density={} width={} robot_radius={} speed={} horizon={} sensing_range={} "
      "box_side=[{},{}] box_speed_max_per_v={} goal_speed_max_per_v={} placement_border={} "
      "min_start_goal_distance={} min_start_spacing_per_r={} max_tries={} | mode={} budget_per_robot={} "
      "margin={} hard_penalty={} soft_penalty_per_v={} revisit_radius_per_v={} memory={} screen_cost={}",
      // Unset is written 0, as before density was optional: the shipped specs' hashes stay.
      c.problem, s.robots, s.obstacles, c.density.value_or(0.0), w.width, w.robot_radius, w.robot_speed, w.horizon, w.sensing_range,
      s.box_side_min, s.box_side_max, s.box_speed_max_per_v, s.goal_speed_max_per_v, s.placement_border,
      s.min_start_goal_distance, s.min_start_spacing_per_r, s.max_tries,
      c.episode.mode == PlanningMode::centralized ? "centralized" : "decentralized", p.budget_per_robot, p.margin,
      p.hard_penalty, p.soft_penalty_per_v, p.revisit_radius_per_v, p.memory, p.screen_cost);
}

std::string zip_text(const std::vector<std::string>& group) {
  std::string s;
  for (const auto& k : group) s += (s.empty() ? "" : " ") + k;
  return s;
}

// The condition at one point: the defaults with the point's values applied in order,
// then a density's width (whatever the order of the settings). Validation builds it the
// same way, so what is validated is what runs; given `in`, a setting that cannot apply
// (an unknown paper problem) fails at its spec line.
Condition make_condition(const Assignment& a, bool with_label, const Reader* in = nullptr) {
  Condition c;
  std::string label;
  for (const auto& [axis, value] : a) {
    try {
      axis->setting->apply(c, *value);
    } catch (const Error& e) {
      if (in == nullptr) throw;
      in->fail(axis->where, axis->field, with_written_value(e.what(), *value));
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

// Conditions: the product of the world's and the planner's axes. Every point is
// validated, one at a time, so an error points at the spec line that set the field.
void read_conditions(const Reader& in, const toml::table& root, SpecExpansion& out) {
  const toml::node* wn = root.get("world");
  if (wn == nullptr) in.fail(root.source(), "world", "missing table [world]");
  if (!wn->is_table()) in.wrong_type(*wn, "world", "a table [world]");
  const toml::table& world = *wn->as_table();
  const toml::table* planner = root["planner"].as_table();
  if (root.get("planner") != nullptr && planner == nullptr) in.fail(*root.get("planner"), "planner", "expected a table");
  std::vector<Axis> axes = read_axes(in, &world, world_settings(), "world.");
  auto zips = in.zips(world, axes, "world.");
  std::vector<Axis> paxes = read_axes(in, planner, planner_settings(), "planner.");
  const auto pzips = planner != nullptr ? in.zips(*planner, paxes, "planner.") : decltype(zips){};
  axes.insert(axes.end(), std::make_move_iterator(paxes.begin()), std::make_move_iterator(paxes.end()));
  zips.insert(zips.end(), pzips.begin(), pzips.end());
  const auto density = std::find_if(axes.begin(), axes.end(), [](const Axis& a) { return a.key == "density"; });
  if (density != axes.end() && world.get("width") != nullptr) {
    in.fail(density->where, density->field, "cannot be combined with world.width, which it sets");
  }
  for (const auto& g : zips) out.condition_zips.push_back(zip_text(g));
  out.conditions = Grid(std::move(axes), zips);
  const Grid& grid = out.conditions;
  if (grid.size() > in.max_tasks()) {
    in.fail(world.source(), "world", fmt::format("more than {} conditions; at most {} tasks in all", in.max_tasks(),
                                                 in.max_tasks()));
  }
  out.min_budget = std::numeric_limits<int>::max();
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const Assignment a = grid.point(i);
    const Condition c = make_condition(a, false, &in);
    try {
      if (c.density) require_in_open_closed("world.density", *c.density, 0.0, 1e6);
      c.scenario.validate();
      c.episode.problem.validate();
    } catch (const Error& e) {
      // Point at the spec line that set the offending field, else at [world].
      const std::string msg = e.what();
      for (const auto& [axis, value] : a) {
        const std::string prefix = std::string(axis->setting->field) + ": ";
        if (msg.rfind(prefix, 0) == 0) in.fail(axis->where, axis->field, with_written_value(msg.substr(prefix.size()), *value));
      }
      in.fail(world.source(), "world", msg);
    }
    out.min_budget = std::min(out.min_budget, c.episode.problem.budget_per_robot);
  }
}

// The variant at one point of an [[algorithms]] table's grid.
AlgorithmVariant make_variant(const std::string& algorithm, const Assignment& a) {
  AlgorithmVariant v{algorithm, {}, algorithm};
  for (const auto& [axis, value] : a) {
    v.params[axis->key] = value->number;
    if (axis->values.size() > 1) v.label += fmt::format(" {}={}", axis->key, value->str());
  }
  return v;
}

std::vector<VariantBlock> read_variants(const Reader& in, const toml::table& root, int min_budget,
                                        std::size_t conditions, const std::vector<std::string>& plugins) {
  const toml::node* an = root.get("algorithms");
  const toml::array* list = an != nullptr ? an->as_array() : nullptr;
  if (list == nullptr || list->empty() || !list->is_array_of_tables()) {
    in.fail(an != nullptr ? an->source() : root.source(), "algorithms",
            "missing; give at least one [[algorithms]] table with a name");
  }
  std::vector<VariantBlock> out;
  std::size_t total = 0;
  for (std::size_t k = 0; k < list->size(); ++k) {
    const toml::table& t = *list->get(k)->as_table();
    const std::string prefix = fmt::format("algorithms[{}].", k);
    const toml::node* nn = t.get("name");
    if (nn == nullptr) in.fail(t.source(), prefix + "name", "missing; a registered algorithm (swarmbench algorithms)");
    if (!nn->is_string()) in.wrong_type(*nn, prefix + "name", "a string, a registered algorithm's name");
    const auto name = nn->value<std::string>();
    const AlgorithmInfo* info = nullptr;
    for (const auto& a : algorithms()) {
      if (a.name == *name) info = &a;
    }
    if (info == nullptr) {
      // The registry's own message names the CLI flag; a spec's error names the spec key.
      std::vector<std::string> names;
      std::string known;
      for (const auto& a : algorithms()) {
        names.push_back(a.name);
        known += (known.empty() ? "" : ", ") + a.name;
      }
      const std::string hint = plugins.empty() ? "" : "; the spec's plugins are not loaded here: give them with --plugin PATH";
      in.fail(*nn, prefix + "name", fmt::format("unknown algorithm '{}'; did you mean '{}'? known: {}{}", *name,
                                                closest_name(*name, names), known, hint));
    }
    std::vector<Axis> axes;
    const toml::node* pn = t.get("params");
    const toml::table* params = pn != nullptr ? pn->as_table() : nullptr;
    if (pn != nullptr && params == nullptr) in.fail(*pn, prefix + "params", "expected a table of name = value");
    if (params != nullptr) {
      for (const auto& [key, node] : *params) {
        Axis a = in.axis(std::string(key.str()), node, prefix + "params." + std::string(key.str()));
        for (Value& v : a.values) {
          if (!v.is_text) continue;
          // A choice's name stands for its index; the label keeps the name.
          try {
            v.number = param_value(*name, a.key, v.text);
          } catch (const Error& e) {
            in.fail(node, prefix + "params." + a.key, e.what());
          }
        }
        axes.push_back(std::move(a));
      }
    }
    const auto zips = params != nullptr ? in.zips(t, axes, prefix) : std::vector<std::vector<std::string>>{};
    VariantBlock block{*name, Grid(std::move(axes), zips), {}, total};
    for (const auto& g : zips) block.zips.push_back(zip_text(g));
    total = block.grid.size() > in.max_tasks() - total ? in.max_tasks() + 1 : total + block.grid.size();
    if (total > in.max_tasks() / conditions) {
      in.fail(t.source(), "spec", fmt::format("more than {} tasks (conditions x variants x runs); at most {}",
                                              in.max_tasks(), in.max_tasks()));
    }
    for (std::size_t i = 0; i < block.grid.size(); ++i) {
      const Assignment a = block.grid.point(i);
      try {
        check_algorithm(*name, make_variant(*name, a).params, static_cast<std::size_t>(min_budget));
      } catch (const Error& e) {
        toml::source_region where = t.source();
        const std::string msg = e.what();
        for (const auto& [axis, value] : a) {
          if (msg.rfind(info->name + "." + axis->key + ":", 0) == 0 ||
              msg.find("unknown parameter '" + axis->key + "'") != std::string::npos) {
            where = axis->where;
          }
        }
        in.fail(where, prefix.substr(0, prefix.size() - 1), e.what());
      }
    }
    out.push_back(std::move(block));
  }
  return out;
}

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
  return s;
}

}  // namespace

std::size_t ExperimentSpec::condition_count() const { return expansion->conditions.size(); }
std::size_t ExperimentSpec::variant_count() const { return expansion->variants; }

Condition ExperimentSpec::condition(std::size_t i) const {
  if (i >= condition_count()) throw std::out_of_range(fmt::format("spec: no condition {}", i));
  return make_condition(expansion->conditions.point(i), true);
}

AlgorithmVariant ExperimentSpec::variant(std::size_t i) const {
  if (i >= variant_count()) throw std::out_of_range(fmt::format("spec: no variant {}", i));
  const VariantBlock& b = expansion->block_of(i);
  return make_variant(b.algorithm, b.grid.point(i - b.first));
}

const std::string& ExperimentSpec::variant_algorithm(std::size_t i) const {
  if (i >= variant_count()) throw std::out_of_range(fmt::format("spec: no variant {}", i));
  return expansion->block_of(i).algorithm;
}

Task ExperimentSpec::task(std::size_t id) const {
  if (id >= task_count()) throw std::out_of_range(fmt::format("spec: no task {}", id));
  const std::size_t v = variant_count();
  const auto r = static_cast<std::size_t>(runs);
  Task t;
  t.id = id;
  t.variant = id % v;
  t.run = static_cast<int>((id / v) % r) + 1;
  t.condition = id / (v * r);
  return t;
}

const std::vector<std::string> spec_top_keys{"name",        "description", "plugins", "runs",      "master_seed",
                                             "table",       "world",       "planner", "algorithms"};
const std::vector<std::string> range_keys{"from", "to", "step"};
const std::vector<std::string> algorithm_keys{"name", "params", "zip"};

// Every key of the spec format as a dotted field, for suggestions across tables.
std::vector<std::string> spec_schema() {
  std::vector<std::string> all = spec_top_keys;
  for (const auto& k : keys_of(world_settings())) all.push_back("world." + k);
  all.emplace_back("world.zip");
  for (const auto& k : keys_of(planner_settings())) all.push_back("planner." + k);
  all.emplace_back("planner.zip");
  for (const auto& k : algorithm_keys) all.push_back("algorithms[]." + k);
  return all;
}

// Every unknown key of the file, refused together before anything else is read, so one
// run shows every typo. (An algorithm's parameters are checked by the algorithm.)
void refuse_unknown_keys(const Reader& in, const toml::table& root) {
  UnknownKeys unknown("spec", in.source(), spec_schema());
  unknown.check(root, spec_top_keys, "");
  auto ranges = [&](const toml::table& t, const std::string& prefix) {
    for (const auto& [key, node] : t) {
      if (const toml::table* r = node.as_table()) unknown.check(*r, range_keys, prefix + std::string(key.str()) + ".");
    }
  };
  for (const auto& [table, settings] : {std::pair{"world", &world_settings()}, std::pair{"planner", &planner_settings()}}) {
    const toml::table* t = root[table].as_table();
    if (t == nullptr) continue;
    std::vector<std::string> allowed = keys_of(*settings);
    allowed.emplace_back("zip");
    unknown.check(*t, allowed, std::string(table) + ".");
    ranges(*t, std::string(table) + ".");
  }
  if (const toml::array* list = root["algorithms"].as_array()) {
    for (std::size_t k = 0; k < list->size(); ++k) {
      const toml::table* t = list->get(k)->as_table();
      if (t == nullptr) continue;
      const std::string prefix = fmt::format("algorithms[{}].", k);
      unknown.check(*t, algorithm_keys, prefix);
      if (const toml::table* params = (*t)["params"].as_table()) ranges(*params, prefix + "params.");
    }
  }
  unknown.throw_if_any();
}

// `plugins = ["path.so", ...]`: the paths as written; with a base folder, each is loaded
// (relative to it) before the algorithms are read.
std::vector<std::string> read_plugins(const Reader& in, const toml::table& root, const std::filesystem::path* base) {
  std::vector<std::string> out;
  const toml::node* n = root.get("plugins");
  if (n == nullptr) return out;
  const toml::array* list = n->as_array();
  if (list == nullptr) in.fail(*n, "plugins", "expected an array of plugin paths (shared libraries)");
  for (std::size_t i = 0; i < list->size(); ++i) {
    const toml::node& item = *list->get(i);
    const auto path = item.value<std::string>();
    const std::string field = fmt::format("plugins[{}]", i);
    if (!path) in.wrong_type(item, field, "a string, a plugin's path (a shared library)");
    if (path->empty()) in.fail(item, field, "expected a plugin's path (a shared library)");
    out.push_back(*path);
    if (base == nullptr) continue;
    const std::filesystem::path p(*path);
    const std::filesystem::path file = p.is_absolute() || base->empty() ? p : *base / p;
    std::error_code error;
    if (!std::filesystem::exists(file, error) && !loaded_plugins().empty()) {
      // The plugins given with --plugin stand in for a spec's that is not where it says.
      fmt::print(stderr, "spec {}: {}: {} not found; using the plugins given with --plugin\n", in.source(), field,
                 file.string());
      continue;
    }
    try {
      load_plugin(file.string());
    } catch (const Error& e) {
      std::string what = e.what();
      if (what.rfind("--plugin: ", 0) == 0) what.erase(0, 10);
      in.fail(item, field, what);
    }
  }
  return out;
}

// A spec's name is also its default database's file name, results/<name>.db.
void check_name(const Reader& in, const toml::table& root, const std::string& name) {
  const auto ok_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'; };
  if (name.empty() || name.size() > 100 || !std::isalnum(static_cast<unsigned char>(name.front())) ||
      !std::all_of(name.begin(), name.end(), ok_char)) {
    in.fail(*root.get("name"), "name",
            fmt::format("'{}' is not allowed; allowed 1 to 100 letters, digits, '.', '_' or '-', starting with a letter "
                        "or digit (it names results/<name>.db)",
                        name));
  }
}

ExperimentSpec parse_spec(const std::string& text, const std::string& source, std::size_t max_tasks,
                          const std::filesystem::path* plugin_base) {
  const toml::table root = parse_toml(text, "spec", source);
  const Reader in(source, max_tasks);
  refuse_unknown_keys(in, root);
  ExperimentSpec spec;
  spec.source = source;
  spec.text = text;
  spec.plugins = read_plugins(in, root, plugin_base);
  const toml::node* nn = root.get("name");
  if (nn == nullptr) in.fail(root.source(), "name", "missing; every spec has a name");
  if (!nn->is_string()) in.wrong_type(*nn, "name", "a string (it names results/<name>.db)");
  const std::string name = nn->value_or(std::string{});
  check_name(in, root, name);
  spec.name = name;
  if (const toml::node* d = root.get("description")) {
    if (!d->is_string()) in.wrong_type(*d, "description", "a string");
    spec.description = d->value_or(std::string{});
  }
  if (const toml::node* t = root.get("table")) {
    const auto view = t->value<std::string>();
    if (!view) in.wrong_type(*t, "table", "a string, \"conditions\" or \"pooled\"");
    if (*view != "conditions" && *view != "pooled") {
      in.fail(*t, "table", "not allowed; allowed \"conditions\" (one block per condition) or \"pooled\" (over problems)");
    }
    spec.pooled_table = *view == "pooled";
  }
  if (const toml::node* r = root.get("runs")) {
    if (!r->is_integer()) in.wrong_type(*r, "runs", "an integer in [1, 100000]");
    const auto runs = r->value<std::int64_t>();
    if (!runs || *runs < 1 || *runs > 100000) in.fail(*r, "runs", "out of range; allowed [1, 100000], integer");
    spec.runs = static_cast<int>(*runs);
  }
  if (const toml::node* s = root.get("master_seed")) {
    if (!s->is_integer()) in.wrong_type(*s, "master_seed", "an integer in [0, 9223372036854775807]");
    const auto seed = s->value<std::int64_t>();
    if (!seed || *seed < 0) in.fail(*s, "master_seed", "out of range; allowed [0, 9223372036854775807], integer");
    spec.master_seed = static_cast<std::uint64_t>(*seed);
  }
  auto e = std::make_shared<SpecExpansion>();
  read_conditions(in, root, *e);
  e->blocks = read_variants(in, root, e->min_budget, e->conditions.size(), spec.plugins);
  e->variants = e->blocks.back().first + e->blocks.back().grid.size();
  spec.expansion = e;
  if (spec.task_count() > max_tasks) {
    in.fail(root.source(), "spec", fmt::format("{} tasks (conditions x variants x runs); at most {}", spec.task_count(),
                                               max_tasks));
  }
  spec.canonical = spec_canonical(spec, *e);
  spec.hash = fmt::format("{:016x}", hash_name(spec.canonical));
  return spec;
}

ExperimentSpec load_spec(const std::string& path) {
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  return parse_spec(read_text_file(path, "spec"), path, default_max_tasks, &base);
}

std::vector<std::string> shipped_spec_names() {
  std::vector<std::string> names;
  for (const auto& s : shipped_specs()) names.emplace_back(s.name);
  return names;
}

ExperimentSpec shipped_spec(const std::string& name) {
  for (const auto& s : shipped_specs()) {
    if (s.name == name) return parse_spec(std::string(s.text), fmt::format("experiments/specs/{}.toml", name));
  }
  std::string known;
  for (const auto& n : shipped_spec_names()) known += (known.empty() ? "" : ", ") + n;
  throw Error(fmt::format("reproduce: unknown spec '{}'; did you mean '{}'? shipped: {}", name,
                          closest_name(name, shipped_spec_names()), known));
}

}  // namespace swarmbench
