#pragma once
// Small pieces every searching algorithm needs, on the framework's Rng.
#include <vector>

#include <Eigen/Core>

#include "core/random.hpp"

namespace swarmbench {

// x ~ U[lo, hi] coordinate-wise.
void uniform_in_box(Rng& rng, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                    Eigen::Ref<Eigen::VectorXd> x);
// Mirrors each coordinate back across the bound it crossed, then clamps (for steps
// longer than the box).
void reflect_into_box(Eigen::Ref<Eigen::VectorXd> x, const Eigen::VectorXd& lo,
                      const Eigen::VectorXd& hi);
// Fisher-Yates, so the permutation depends only on the Rng.
void shuffle(std::vector<int>& items, Rng& rng);

}  // namespace swarmbench
