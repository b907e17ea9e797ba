#pragma once
// One or more episodes as a single self-contained, offline HTML page that plays them:
// inline SVG, an inline script and style (analysis/viewer/), no network, no other file.
// Contract:
// - the frames are the Recordings' own, embedded as one compact JSON array (numbers in
//   their shortest round-trip form, so the page's positions equal the trajectory CSV's);
// - play, pause, step back and forward, a scrubber, speed and the frame number; the page
//   starts playing when opened, and `#frame=N` in its URL opens frame N paused;
// - robots (discs, optional sensing range), their trails, boxes moving over their faint
//   tracks, goals (a ring once captured), and each collision marked by kind at its step;
// - every robot is a <circle class="robot" data-episode=E data-robot=I> whose cx, cy are
//   its world coordinates at the frame shown; hovering it shows its TPD so far
//   (|path so far - ideal pursuer's path so far|, the run's own TPD at the last frame)
//   and its distance to its goal;
// - several episodes (of one world) play side by side, in sync: one that ended earlier
//   stays at its last frame.
#include <ostream>
#include <string>
#include <vector>

#include "core/metrics.hpp"
#include "core/recording.hpp"

namespace swarmbench {

struct EpisodeView {
  const Recording* recording = nullptr;
  const EpisodeMetrics* metrics = nullptr;
  std::string title;
};

void write_episode_html(const std::vector<EpisodeView>& views, const std::string& title, std::ostream& out);

}  // namespace swarmbench
