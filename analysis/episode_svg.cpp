#include "analysis/episode_svg.hpp"

#include <array>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "analysis/text_table.hpp"

namespace swarmbench {
namespace {

constexpr std::array<const char*, 10> palette{"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                              "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                                              "#bcbd22", "#17becf"};
constexpr double canvas = 800.0;  // pixels for the workspace
constexpr double pad = 20.0;
constexpr double header = 70.0;


class Plot {
 public:
  Plot(double width, std::ostream& out) : scale_(canvas / width), width_(width), out_(out) {}
  double x(double wx) const { return pad + wx * scale_; }
  double y(double wy) const { return header + (width_ - wy) * scale_; }  // y grows upward
  double len(double w) const { return w * scale_; }

  template <typename Points>
  void polyline(const Points& pts, const char* color, double stroke, const char* extra) {
    if (pts.size() < 2) return;
    fmt::print(out_, R"(<polyline fill="none" stroke="{}" stroke-width="{:.2f}" {} points=")",
               color, stroke, extra);
    for (const Vec2& p : pts) fmt::print(out_, "{:.2f},{:.2f} ", x(p.x()), y(p.y()));
    out_ << "\"/>\n";
  }

  void box(const Vec2& c, double side, const char* style) {
    fmt::print(out_, R"(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" {}/>)" "\n",
               x(c.x() - 0.5 * side), y(c.y() + 0.5 * side), len(side), len(side), style);
  }

  void cross(const Vec2& c, double size, const char* color) {
    const double h = len(size) / 2.0;
    fmt::print(out_,
               R"(<path d="M{:.2f},{:.2f}L{:.2f},{:.2f}M{:.2f},{:.2f}L{:.2f},{:.2f}" stroke="{}" )"
               R"(stroke-width="2.5"/>)" "\n",
               x(c.x()) - h, y(c.y()) - h, x(c.x()) + h, y(c.y()) + h, x(c.x()) - h,
               y(c.y()) + h, x(c.x()) + h, y(c.y()) - h, color);
  }

 private:
  double scale_;
  double width_;
  std::ostream& out_;
};

// Each robot's path from its start (a square) to where it ended (a circle), its goal's
// track dotted and the goal at the end a star, in the robot's colour.
void draw_robots(const Recording& rec, Plot& plot, std::ostream& out) {
  const double r = rec.config.robot_radius;
  const Frame& first = rec.frames.front();
  const Frame& last = rec.frames.back();
  for (std::size_t i = 0; i < first.robots.size(); ++i) {
    const char* color = palette[i % palette.size()];
    std::vector<Vec2> goal_track;
    std::vector<Vec2> robot_track;
    for (const Frame& f : rec.frames) {
      goal_track.push_back(f.goals[i]);
      robot_track.push_back(f.robots[i]);
    }
    plot.polyline(goal_track, color, 1.2, R"(stroke-dasharray="2 3")");
    plot.polyline(robot_track, color, 2.0, "");
    const Vec2& s = first.robots[i];
    fmt::print(out, R"(<rect x="{:.2f}" y="{:.2f}" width="8" height="8" fill="{}"/>)" "\n",
               plot.x(s.x()) - 4, plot.y(s.y()) - 4, color);
    const Vec2& e = last.robots[i];
    fmt::print(out, R"(<circle cx="{:.2f}" cy="{:.2f}" r="{:.2f}" fill="{}" stroke="black"/>)" "\n",
               plot.x(e.x()), plot.y(e.y()), std::max(2.0, plot.len(r)), color);
    const Vec2& g = last.goals[i];
    fmt::print(out, R"(<text x="{:.2f}" y="{:.2f}" fill="{}" font-size="18" text-anchor="middle" )"
               R"(dominant-baseline="central">&#9733;</text>)" "\n",
               plot.x(g.x()), plot.y(g.y()), color);
  }
}

}  // namespace

void write_episode_svg(const Recording& rec, const EpisodeMetrics& m, const std::string& title,
                       std::ostream& out) {
  const double w = rec.config.width;
  const double r = rec.config.robot_radius;
  Plot plot(w, out);
  const Frame& first = rec.frames.front();
  const Frame& last = rec.frames.back();
  const double total_w = canvas + 2 * pad;
  const double total_h = header + canvas + 60.0;
  fmt::print(out,
             R"(<svg xmlns="http://www.w3.org/2000/svg" width="{0}" height="{1}" viewBox="0 0 {0} {1}" )"
             R"(font-family="sans-serif" font-size="14">)" "\n",
             total_w, total_h);
  fmt::print(out, R"(<rect width="100%" height="100%" fill="white"/>)" "\n");
  fmt::print(out, R"(<text x="{}" y="28" font-size="18" font-weight="bold">{}</text>)" "\n", pad,
             html_escape(title));
  fmt::print(out,
             R"(<text x="{}" y="52">steps {} of {}; captured {}/{}; TPD {:.1f}; AUTD {:.1f}; )"
             R"(collisions: {} obstacle, {} robot</text>)" "\n",
             pad, m.steps, rec.config.horizon, m.captured, m.robots, m.tpd, m.autd,
             m.collisions.boxes(), m.collisions.robot);
  fmt::print(out, R"(<rect x="{}" y="{}" width="{}" height="{}" fill="#fafafa" stroke="black"/>)" "\n",
             pad, header, canvas, canvas);

  for (std::size_t b = 0; b < first.boxes.size(); ++b) {
    std::vector<Vec2> track;
    for (const Frame& f : rec.frames) track.push_back(f.boxes[b]);
    plot.box(first.boxes[b], rec.box_sides[b],
             R"(fill="none" stroke="#999" stroke-dasharray="4 3")");
    plot.polyline(track, "#999", 1.0, "");
    plot.box(last.boxes[b], rec.box_sides[b], R"(fill="#777" fill-opacity="0.55" stroke="#333")");
  }
  draw_robots(rec, plot, out);
  for (const Collision& c : rec.collisions) {
    const Frame& at = rec.frames[static_cast<std::size_t>(c.step)];
    if (c.is_box()) {
      plot.box(at.boxes[c.other], rec.box_sides[c.other],
               R"(fill="none" stroke="#e00000" stroke-width="0.8" stroke-opacity="0.6")");
    }
    plot.cross(rec.frames[static_cast<std::size_t>(c.step)].robots[c.robot], 1.2 * r, "#e00000");
  }
  const double ly = header + canvas + 24.0;
  fmt::print(out,
             R"(<text x="{}" y="{}" xml:space="preserve">&#9632; start   &#9679; end   )"
             R"(&#9733; goal at end   dotted: goal track   <tspan fill="#e00000">&#10006; collision</tspan></text>)" "\n",
             pad, ly);
  fmt::print(out,
             R"(<text x="{}" y="{}" xml:space="preserve">boxes: dashed at t = 0, grey at the end, )"
             R"(thin line their track, red outline where one was hit</text>)" "\n",
             pad, ly + 20.0);
  out << "</svg>\n";
}

}  // namespace swarmbench
