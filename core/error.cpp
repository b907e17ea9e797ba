#include "core/error.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace swarmbench {
namespace {

// The wording with its parts in place: {value}, {allowed}; "{{" and "}}" are one brace.
std::string filled(const BadValue& b) {
  std::string out;
  const std::string_view w = b.wording;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (w.compare(i, 7, "{value}") == 0) {
      out += b.value;
      i += 6;
    } else if (w.compare(i, 9, "{allowed}") == 0) {
      out += b.allowed;
      i += 8;
    } else if ((w[i] == '{' || w[i] == '}') && i + 1 < w.size() && w[i + 1] == w[i]) {
      out += w[i++];
    } else {
      out += w[i];
    }
  }
  return out;
}

std::string message(const BadValue& b, const std::string& place) {
  return (place.empty() ? "" : place + ": ") + b.field + ": " + filled(b);
}

const std::string& nothing() {
  static const std::string empty;
  return empty;
}

}  // namespace

Error::Error(BadValue bad) : Error(std::make_shared<const BadValue>(std::move(bad)), "") {}

Error::Error(std::shared_ptr<const BadValue> bad, std::string place)
    : std::runtime_error(message(*bad, place)),
      bad_(std::move(bad)),
      place_(place.empty() ? nullptr : std::make_shared<const std::string>(std::move(place))) {}

const std::string& Error::field() const noexcept { return bad_ ? bad_->field : nothing(); }
const std::string& Error::value() const noexcept { return bad_ ? bad_->value : nothing(); }
const std::string& Error::allowed() const noexcept { return bad_ ? bad_->allowed : nothing(); }

std::string Error::problem() const { return bad_ ? filled(*bad_) : std::string(what()); }

Error Error::at(const std::string& place) const {
  if (!bad_) return Error(place + ": " + what());
  return Error(bad_, place_ ? place + ": " + *place_ : place);
}

Error Error::with_field(std::string field) const {
  if (!bad_) return *this;
  BadValue b = *bad_;
  b.field = std::move(field);
  return Error(std::make_shared<const BadValue>(std::move(b)), place_ ? *place_ : "");
}

Error Error::with_value(std::string written) const {
  if (!bad_) return *this;
  BadValue b = *bad_;
  b.value = std::move(written);
  return Error(std::make_shared<const BadValue>(std::move(b)), place_ ? *place_ : "");
}

std::string literal_text(std::string_view text) {
  std::string out;
  for (const char c : text) {
    out += c;
    if (c == '{' || c == '}') out += c;
  }
  return out;
}

BadValue out_of_range(std::string field, std::string value, std::string allowed) {
  return {std::move(field), std::move(value), std::move(allowed), "{value} is out of range; allowed {allowed}"};
}

void require(bool ok, const std::string& field, double value, const std::string& allowed) {
  if (!ok) throw Error(out_of_range(field, fmt::format("{}", value), allowed));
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
