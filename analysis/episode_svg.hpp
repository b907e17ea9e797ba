#pragma once
// The paper's Figure 5 for one episode, as a standalone SVG: the workspace, each box
// where it started (dashed), its track and where it ended (filled), each goal's track
// (dashed, in its robot's colour) with a star where it ended, each robot's path from
// its start (square) to its end (disc of radius r), and every collision as a red cross
// (for an obstacle collision, with that box outlined in red where it was then).
#include <ostream>
#include <string>

#include "core/metrics.hpp"
#include "core/recording.hpp"

namespace swarmbench {

void write_episode_svg(const Recording& recording, const EpisodeMetrics& metrics,
                       const std::string& title, std::ostream& out);

}  // namespace swarmbench
