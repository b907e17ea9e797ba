#include "experiments/spec_toml.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "experiments/spec_settings.hpp"

namespace swarmbench::spec_detail {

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

Value SpecReader::scalar(const toml::node& n, const std::string& field) const {
  if (const auto* f = n.as_floating_point()) return {f->get(), "", false};
  if (const auto* i = n.as_integer()) return {static_cast<double>(i->get()), "", false};
  if (const auto* s = n.as_string()) return {0.0, s->get(), true};
  if (const auto* b = n.as_boolean()) return {b->get() ? 1.0 : 0.0, "", false};
  fail(n, field, "expected a number, a word, a list or a range");
}

Axis SpecReader::axis(const std::string& key, const toml::node& n, const std::string& field) const {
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

double SpecReader::number(const toml::table& t, const std::string& key, const std::string& field) const {
  const toml::node* n = t.get(key);
  if (n == nullptr) fail(t.source(), field + "." + key, "missing");
  if (!n->is_number()) wrong_type(*n, field + "." + key, "a finite number");
  const Value v = scalar(*n, field + "." + key);
  if (!std::isfinite(v.number)) fail(*n, field + "." + key, "expected a finite number");
  return v.number;
}

std::vector<std::vector<std::string>> SpecReader::zips(const toml::table& t, const std::vector<Axis>& axes,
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

namespace {

const std::vector<std::string> spec_top_keys{"name",        "description", "plugins", "runs",      "master_seed",
                                             "table",       "world",       "planner", "algorithms",
                                             "record",      "numerics"};
const std::vector<std::string> record_keys{"convergence_every"};
const std::vector<std::string> range_keys{"from", "to", "step"};
const std::vector<std::string> algorithm_keys{"name", "params", "zip"};

// Every key of the spec format as a dotted field, for suggestions across tables.
std::vector<std::string> spec_schema() {
  std::vector<std::string> all = spec_top_keys;
  for (const auto& k : keys_of(spec_world_settings())) all.push_back("world." + k);
  all.emplace_back("world.zip");
  for (const auto& k : keys_of(spec_planner_settings())) all.push_back("planner." + k);
  all.emplace_back("planner.zip");
  for (const auto& k : algorithm_keys) all.push_back("algorithms[]." + k);
  for (const auto& k : record_keys) all.push_back("record." + k);
  return all;
}

}  // namespace

void refuse_unknown_keys(const SpecReader& in, const toml::table& root) {
  UnknownKeys unknown = in.unknown_keys(spec_schema());
  unknown.check(root, spec_top_keys, "");
  auto ranges = [&](const toml::table& t, const std::string& prefix) {
    for (const auto& [key, node] : t) {
      if (const toml::table* r = node.as_table()) unknown.check(*r, range_keys, prefix + std::string(key.str()) + ".");
    }
  };
  for (const auto& [table, settings] : {std::pair{"world", &spec_world_settings()}, std::pair{"planner", &spec_planner_settings()}}) {
    const toml::table* t = root[table].as_table();
    if (t == nullptr) continue;
    std::vector<std::string> allowed = keys_of(*settings);
    allowed.emplace_back("zip");
    unknown.check(*t, allowed, std::string(table) + ".");
    ranges(*t, std::string(table) + ".");
  }
  if (const toml::table* t = root["record"].as_table()) unknown.check(*t, record_keys, "record.");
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

}  // namespace swarmbench::spec_detail
