#include "algorithms/params.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"

namespace swarmbench {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

bool parse_number(const std::string& text, double& v) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

std::string ParamSpec::range_text() const {
  if (kind == ParamKind::choice) return "one of: " + joined(choices);
  return fmt::format("{}{}, {}{}{}", range.lo_open ? "(" : "[", range.lo, range.hi, range.hi_open ? ")" : "]",
                     kind == ParamKind::integer ? ", integer" : "");
}

bool ParamSpec::admits(double v) const {
  if (!std::isfinite(v)) return false;
  if (kind != ParamKind::real && v != std::floor(v)) return false;
  const bool above = range.lo_open ? v > range.lo : v >= range.lo;
  const bool below = range.hi_open ? v < range.hi : v <= range.hi;
  return above && below;
}

std::string ParamSpec::value_text(double v) const {
  if (kind == ParamKind::choice && admits(v)) return choices[static_cast<std::size_t>(v)];
  return fmt::format("{}", v);
}

double ParamSpec::parse(const std::string& algorithm, const std::string& text) const {
  if (kind == ParamKind::choice) {
    const auto it = std::find(choices.begin(), choices.end(), text);
    if (it != choices.end()) return static_cast<double>(it - choices.begin());
  }
  double v = 0.0;
  if (!parse_number(text, v)) {
    throw Error(BadValue{algorithm + "." + name, text, range_text(),
                         kind == ParamKind::choice ? "'{value}' is not a choice; allowed {allowed}"
                                                   : "'{value}' is not a number; allowed {allowed}"});
  }
  return v;
}

const ParamSpec& find_param(const std::string& algorithm, const std::vector<ParamSpec>& specs,
                            const std::string& name) {
  const auto spec = std::find_if(specs.begin(), specs.end(), [&](const auto& s) { return s.name == name; });
  if (spec != specs.end()) return *spec;
  // The field is the algorithm, whose parameters the name was looked up in; the value is
  // the name.
  if (specs.empty()) {
    throw Error(BadValue{algorithm, name, "",
                         "unknown parameter '{value}'; " + literal_text(algorithm) + " has no parameters"});
  }
  std::vector<std::string> names;
  for (const auto& s : specs) names.push_back(s.name);
  throw Error(BadValue{algorithm, name, joined(names),
                       "unknown parameter '{value}'; did you mean '" + literal_text(closest_name(name, names)) +
                           "'? parameters: {allowed}"});
}

Params::Params(std::string algorithm, const std::vector<ParamSpec>& specs, const ParamValues& given)
    : algorithm_(std::move(algorithm)) {
  for (const auto& s : specs) values_[s.name] = s.default_value;
  for (const auto& [name, value] : given) {
    const ParamSpec& spec = find_param(algorithm_, specs, name);
    if (!spec.admits(value)) {
      throw Error(out_of_range(algorithm_ + "." + name, fmt::format("{}", value), spec.range_text()));
    }
    values_[name] = value;
  }
}

double Params::operator[](std::string_view name) const {
  const auto it = values_.find(std::string(name));
  if (it == values_.end()) throw std::logic_error(fmt::format("{}: no parameter {}", algorithm_, name));
  return it->second;
}

void require_within_budget(const std::string& algorithm, const char* parameter, int value, int minimum,
                           std::size_t budget) {
  if (value < 0 || static_cast<std::size_t>(value) > budget) {
    throw Error(BadValue{fmt::format("{}.{}", algorithm, parameter), fmt::format("{}", value),
                         fmt::format("[{}, {}]", minimum, budget),
                         fmt::format("{{value}} is out of range for a budget of {} evaluations; allowed {{allowed}}", budget)});
  }
}

std::pair<std::string, std::string> split_param_assignment(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    throw Error(fmt::format("--param: '{}' is not of the form name=value", text));
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

}  // namespace swarmbench
