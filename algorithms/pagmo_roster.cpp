#include "algorithms/pagmo_roster.hpp"

#include <utility>

namespace swarmbench {

std::vector<AlgorithmInfo> pagmo_roster() {
  std::vector<AlgorithmInfo> all;
  for (auto family : {pagmo_de_family, pagmo_evolutionary_family, pagmo_swarm_family, pagmo_local_family}) {
    for (AlgorithmInfo& info : family()) all.push_back(std::move(info));
  }
  return all;
}

}  // namespace swarmbench
