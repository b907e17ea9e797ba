#include "core/error.hpp"

#include <cmath>

#include <fmt/format.h>

namespace swarmbench {

void require(bool ok, const std::string& field, double value, const std::string& allowed) {
  if (!ok) throw Error(fmt::format("{}: {} is out of range; allowed {}", field, value, allowed));
}

double require_in_range(const std::string& field, double value, double lo, double hi) {
  require(std::isfinite(value) && value >= lo && value <= hi, field, value,
          fmt::format("[{}, {}]", lo, hi));
  return value;
}

double require_in_open_closed(const std::string& field, double value, double lo, double hi) {
  require(std::isfinite(value) && value > lo && value <= hi, field, value,
          fmt::format("({}, {}]", lo, hi));
  return value;
}

}  // namespace swarmbench
