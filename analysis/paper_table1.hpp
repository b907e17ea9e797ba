#pragma once
// The paper's Table 1 as published (analysis/data/table1.csv, compiled in): the values
// printed beside ours, never used to tune or judge anything but the comparison itself.
#include <array>
#include <vector>

namespace swarmbench {

struct PaperRow {
  int problem = 0;
  int obstacles = 0;
  int robots = 0;
  std::array<double, 3> atpd{};  // hbmo-tabu, aco, pso
  std::array<double, 3> autd{};
};

inline constexpr std::array<const char*, 3> paper_algorithms{"hbmo-tabu", "aco", "pso"};

const std::vector<PaperRow>& paper_table1();

}  // namespace swarmbench
