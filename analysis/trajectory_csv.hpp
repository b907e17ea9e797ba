#pragma once
// An episode as a long-format CSV: one row per (t, kind, id) with kind robot, goal or
// box. Numbers are written in their shortest exact form, so equal episodes give
// byte-identical files.
#include <ostream>

#include "core/recording.hpp"

namespace swarmbench {

void write_trajectory_csv(const Recording& recording, std::ostream& out);

}  // namespace swarmbench
