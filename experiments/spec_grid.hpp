#pragma once
// A spec's swept settings: each setting with its values (Axis), and their Cartesian
// product (Grid), zipped axes varying in step.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

namespace swarmbench::spec_detail {

struct SpecSetting;

// One value of a swept setting: a number or a word.
struct Value {
  double number = 0.0;
  std::string text;
  bool is_text = false;
  // The value as the spec gives it and the canonical form writes it: the word, or the
  // number's shortest round-trip text.
  std::string str() const;
};

// A setting with its alternatives and where the spec gave it.
struct Axis {
  std::string key;    // "robots", "alpha": what zip groups and labels name
  std::string field;  // "world.robots", "algorithms[0].params.alpha": what errors name
  std::vector<Value> values;
  toml::source_region where;
  const SpecSetting* setting = nullptr;  // a world or planner axis: how to apply it
};

// One point of a grid: the value of each axis, zipped groups together, in the order
// the axes are applied.
using Assignment = std::vector<std::pair<const Axis*, const Value*>>;

// The Cartesian product over axes, zipped groups counting as one axis, the first varying
// slowest. It is never built: point i decodes in mixed radix, so a sweep costs memory for
// its axes only and any point is a pure function of (axes, i).
//
// The point order is part of every stored database (task ids index it), so it is fixed:
// for axes a0 .. an-1 (a group in place of its first member), point i gives the last
// axis index i mod |an-1|, the one before (i / |an-1|) mod |an-2|, and so on.
class Grid {
 public:
  Grid() = default;  // one point, no axes
  // `zips`: groups of axis keys whose values vary in step; the caller has checked that
  // each names axes of equal length and that no key is in two groups. Every axis has
  // at least one value.
  Grid(std::vector<Axis> axes, const std::vector<std::vector<std::string>>& zips);

  // The number of points, saturated at SIZE_MAX (a spec refuses far fewer).
  std::size_t size() const { return size_; }
  const std::vector<Axis>& axes() const { return axes_; }

  // Point i < size(): each axis's value, the axes in the order of `axes()` except that a
  // zip group's members follow its first.
  Assignment point(std::size_t i) const;

 private:
  std::vector<Axis> axes_;
  std::vector<std::vector<std::size_t>> joints_;  // indices into axes_: one per digit
  std::size_t size_ = 1;
};

}  // namespace swarmbench::spec_detail
