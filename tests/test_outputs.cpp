// The trajectory CSV and the episode SVG (analysis/).
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include <gtest/gtest.h>

#include "analysis/episode_svg.hpp"
#include "analysis/trajectory_csv.hpp"
#include "experiments/simulate.hpp"
#include "scenarios/paper_problems.hpp"

namespace swarmbench {
namespace {

SimulateResult episode() {
  SimulateRequest rq;
  rq.problem = 2;
  rq.scenario = paper_problem(2);
  return simulate(rq);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(TrajectoryCsv, OneRowPerFrameAndObject) {
  const SimulateResult r = episode();
  std::ostringstream out;
  write_trajectory_csv(r.recording, out);
  const std::string csv = out.str();
  EXPECT_EQ(csv.rfind("# swarmbench trajectory: width=500 robot_radius=5 speed=16 horizon=150\n"
                      "t,kind,id,x,y,captured,vx,vy,side,heading,delta,to_x,to_y,event,other\n", 0),
            0U);
  const std::size_t per_frame = 5 + 5 + 20;  // robots, goals, boxes of problem 2
  EXPECT_EQ(count(csv, "\n"), 2 + r.recording.frames.size() * per_frame + r.recording.collisions.size());
  EXPECT_EQ(count(csv, ",robot,"), r.recording.frames.size() * 5);
  EXPECT_EQ(count(csv, ",collision,"), r.recording.collisions.size());
  // Robot 0 at t = 0 is the world's start, exactly, with the first step's decision; a
  // local policy (greedy) has no offset to write.
  const Vec2 s = r.initial.state().robots[0];
  const Decision& d = r.recording.decisions.at(0);
  ASSERT_TRUE(std::isnan(d.delta[0]));
  EXPECT_NE(csv.find(fmt::format("0,robot,0,{},{},0,,,,{},,{},{},,\n", s.x(), s.y(), d.heading[0], d.proposed[0].x(),
                                 d.proposed[0].y())),
            std::string::npos);
  // Every box row carries its side and velocity.
  const MovingBox& b = r.initial.state().boxes[3];
  EXPECT_NE(csv.find(fmt::format("0,box,3,{},{},,{},{},{},,,,,,\n", b.center.x(), b.center.y(), b.velocity.x(),
                                 b.velocity.y(), b.side)),
            std::string::npos);
}

TEST(EpisodeSvg, DrawsEveryObjectAndCollision) {
  const SimulateResult r = episode();
  std::ostringstream out;
  write_episode_svg(r.recording, r.metrics, "a <title> & more", out);
  const std::string svg = out.str();
  EXPECT_EQ(svg.rfind("<svg ", 0), 0U);
  EXPECT_NE(svg.find("</svg>\n"), std::string::npos);
  EXPECT_NE(svg.find("a &lt;title&gt; &amp; more"), std::string::npos);
  EXPECT_EQ(count(svg, "<circle "), 5U);                       // robot end positions
  EXPECT_EQ(count(svg, "stroke-dasharray=\"4 3\""), 20U);      // boxes at t = 0
  EXPECT_EQ(count(svg, "stroke=\"#e00000\" stroke-width=\"2.5\""),
            r.recording.collisions.size());                     // one cross per collision
}

}  // namespace
}  // namespace swarmbench
