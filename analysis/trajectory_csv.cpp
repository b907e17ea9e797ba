#include "analysis/trajectory_csv.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

namespace swarmbench {

void write_trajectory_csv(const Recording& recording, std::ostream& out) {
  out << "t,kind,id,x,y,captured\n";
  for (const Frame& f : recording.frames) {
    for (std::size_t i = 0; i < f.robots.size(); ++i) {
      fmt::print(out, "{},robot,{},{},{},{}\n", f.t, i, f.robots[i].x(), f.robots[i].y(),
                 int{f.captured[i]});
    }
    for (std::size_t i = 0; i < f.goals.size(); ++i) {
      fmt::print(out, "{},goal,{},{},{},{}\n", f.t, i, f.goals[i].x(), f.goals[i].y(),
                 int{f.captured[i]});
    }
    for (std::size_t b = 0; b < f.boxes.size(); ++b) {
      fmt::print(out, "{},box,{},{},{},0\n", f.t, b, f.boxes[b].x(), f.boxes[b].y());
    }
  }
}

}  // namespace swarmbench
