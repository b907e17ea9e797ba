#include "experiments/spec_grid.hpp"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

namespace swarmbench::spec_detail {

std::string Value::str() const { return is_text ? text : fmt::format("{}", number); }

Grid::Grid(std::vector<Axis> axes, const std::vector<std::vector<std::string>>& zips) : axes_(std::move(axes)) {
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

Assignment Grid::point(std::size_t i) const {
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

}  // namespace swarmbench::spec_detail
