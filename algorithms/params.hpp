#pragma once
// Named algorithm parameters: each has a default, an allowed range and a one-line
// description. Params validates a user's settings against the specs once, at
// construction, so an optimizer never sees an unknown name, a NaN or a value out of
// range; errors name the parameter as "<algorithm>.<name>" with its range.
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace swarmbench {

struct ParamSpec {
  std::string name;
  double default_value = 0.0;
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;  // (lo, ...
  bool hi_open = false;  // ..., hi)
  bool integer = false;
  std::string description;

  std::string range_text() const;  // "(0, 1)", "[1, 1000], integer"
  bool admits(double value) const;
};

using ParamValues = std::map<std::string, double>;

class Params {
 public:
  // Throws Error on an unknown name (suggesting the closest), a non-finite, non-integer
  // or out-of-range value.
  Params(std::string algorithm, const std::vector<ParamSpec>& specs, const ParamValues& given);

  double operator[](std::string_view name) const;
  int integer(std::string_view name) const { return static_cast<int>((*this)[name]); }
  const ParamValues& values() const { return values_; }
  const std::string& algorithm() const { return algorithm_; }

 private:
  std::string algorithm_;
  ParamValues values_;
};

// Parses "name=value" (the command line's --param); throws Error naming the text.
std::pair<std::string, double> parse_param_assignment(const std::string& text);

}  // namespace swarmbench
