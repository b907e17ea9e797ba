#include "analysis/trajectory_csv.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>
#include <fmt/ostream.h>

namespace swarmbench {

void write_trajectory_csv(const Recording& recording, std::ostream& out) {
  const WorldConfig& c = recording.config;
  fmt::print(out, "# swarmbench trajectory: width={} robot_radius={} speed={} horizon={}\n", c.width,
             c.robot_radius, c.robot_speed, c.horizon);
  out << "t,kind,id,x,y,captured,vx,vy,side,heading,delta,to_x,to_y,event,other\n";
  for (const Frame& f : recording.frames) {
    const auto step = static_cast<std::size_t>(f.t);
    const Decision* d = step < recording.decisions.size() ? &recording.decisions[step] : nullptr;
    for (std::size_t i = 0; i < f.robots.size(); ++i) {
      fmt::print(out, "{},robot,{},{},{},{},,,,", f.t, i, f.robots[i].x(), f.robots[i].y(), int{f.captured[i]});
      if (d != nullptr && f.captured[i] == 0) {
        auto value = [](double x) { return std::isnan(x) ? std::string() : fmt::format("{}", x); };
        fmt::print(out, "{},{},{},{},,\n", value(d->heading[i]), value(d->delta[i]), d->proposed[i].x(),
                   d->proposed[i].y());
      } else {
        out << ",,,,,\n";
      }
    }
    for (std::size_t i = 0; i < f.goals.size(); ++i) {
      fmt::print(out, "{},goal,{},{},{},{},{},{},,,,,,,\n", f.t, i, f.goals[i].x(), f.goals[i].y(),
                 int{f.captured[i]}, f.goal_velocities[i].x(), f.goal_velocities[i].y());
    }
    for (std::size_t b = 0; b < f.boxes.size(); ++b) {
      fmt::print(out, "{},box,{},{},{},,{},{},{},,,,,,\n", f.t, b, f.boxes[b].x(), f.boxes[b].y(),
                 f.box_velocities[b].x(), f.box_velocities[b].y(), recording.box_sides[b]);
    }
  }
  for (const Collision& col : recording.collisions) {
    fmt::print(out, "{},collision,{},,,,,,,,,,,{},{}\n", col.step, col.robot, collision_kind_name(col.kind), col.other);
  }
}

}  // namespace swarmbench
