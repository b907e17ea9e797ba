#include "algorithms/params.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"

namespace swarmbench {

std::string ParamSpec::range_text() const {
  return fmt::format("{}{}, {}{}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]",
                     integer ? ", integer" : "");
}

bool ParamSpec::admits(double v) const {
  if (!std::isfinite(v)) return false;
  if (integer && v != std::floor(v)) return false;
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

Params::Params(std::string algorithm, const std::vector<ParamSpec>& specs, const ParamValues& given)
    : algorithm_(std::move(algorithm)) {
  std::vector<std::string> names;
  for (const auto& s : specs) {
    names.push_back(s.name);
    values_[s.name] = s.default_value;
  }
  for (const auto& entry : given) {
    const std::string& name = entry.first;
    const double value = entry.second;
    const auto spec = std::find_if(specs.begin(), specs.end(), [&](const auto& s) { return s.name == name; });
    if (spec == specs.end()) {
      if (names.empty()) throw Error(fmt::format("{}: unknown parameter '{}'; {} has no parameters", algorithm_, name, algorithm_));
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      throw Error(fmt::format("{}: unknown parameter '{}'; did you mean '{}'? parameters: {}", algorithm_, name,
                              closest_name(name, names), known));
    }
    if (!spec->admits(value)) {
      throw Error(fmt::format("{}.{}: {} is out of range; allowed {}", algorithm_, name, value,
                              spec->range_text()));
    }
    values_[name] = value;
  }
}

double Params::operator[](std::string_view name) const {
  const auto it = values_.find(std::string(name));
  if (it == values_.end()) throw std::logic_error(fmt::format("{}: no parameter {}", algorithm_, name));
  return it->second;
}

std::pair<std::string, double> parse_param_assignment(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw Error(fmt::format("--param: '{}' is not of the form name=value", text));
  }
  const std::string name = text.substr(0, eq);
  const std::string value = text.substr(eq + 1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (ec != std::errc() || end != value.data() + value.size()) {
    throw Error(fmt::format("--param: '{}' in '{}' is not a number", value, text));
  }
  return {name, v};
}

}  // namespace swarmbench
