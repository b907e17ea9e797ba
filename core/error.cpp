#include "core/error.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace swarmbench {

void require(bool ok, const std::string& field, double value, const std::string& allowed) {
  if (!ok) throw Error(fmt::format("{}: {} is out of range; allowed {}", field, value, allowed));
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string closest_name(const std::string& name, const std::vector<std::string>& candidates) {
  auto distance = [&name](const std::string& b) { return edit_distance(name, b); };
  std::string best;
  std::size_t best_distance = ~std::size_t{0};
  for (const auto& c : candidates) {
    const std::size_t d = distance(c);
    if (d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

// The allowed range is formatted only on failure: validation runs once per condition of
// a sweep, up to 10^7 times.
double require_in_range(const std::string& field, double value, double lo, double hi) {
  if (!(std::isfinite(value) && value >= lo && value <= hi)) require(false, field, value, fmt::format("[{}, {}]", lo, hi));
  return value;
}

double require_in_open_closed(const std::string& field, double value, double lo, double hi) {
  if (!(std::isfinite(value) && value > lo && value <= hi)) require(false, field, value, fmt::format("({}, {}]", lo, hi));
  return value;
}

}  // namespace swarmbench
