#include "algorithms/sampling.hpp"

#include <algorithm>
#include <utility>

namespace swarmbench {

void uniform_in_box(Rng& rng, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                    Eigen::Ref<Eigen::VectorXd> x) {
  for (Eigen::Index i = 0; i < x.size(); ++i) x(i) = rng.uniform(lo(i), hi(i));
}

void reflect_into_box(Eigen::Ref<Eigen::VectorXd> x, const Eigen::VectorXd& lo,
                      const Eigen::VectorXd& hi) {
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (x(i) < lo(i)) x(i) = 2.0 * lo(i) - x(i);
    if (x(i) > hi(i)) x(i) = 2.0 * hi(i) - x(i);
    x(i) = std::clamp(x(i), lo(i), hi(i));
  }
}

void shuffle(std::vector<int>& items, Rng& rng) {
  for (std::size_t i = items.size(); i > 1; --i) {
    const auto j = static_cast<std::size_t>(rng.below(i));
    std::swap(items[i - 1], items[j]);
  }
}

}  // namespace swarmbench
