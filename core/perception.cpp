#include "core/perception.hpp"

namespace swarmbench {
namespace {

Knowledge common_knowledge(const World& world) {
  const WorldState& s = world.state();
  Knowledge k;
  k.t = s.t;
  k.robots = s.robots;
  k.active.resize(s.captured.size());
  for (std::size_t i = 0; i < s.captured.size(); ++i) k.active[i] = s.captured[i] == 0 ? 1 : 0;
  for (const MovingGoal& g : s.goals) k.goals.push_back(g.position);
  k.visible.resize(s.robots.size());
  return k;
}

}  // namespace

Knowledge Perception::observe(const World& world) {
  const WorldState& s = world.state();
  const double range = world.config().sensing_range;
  Knowledge k = common_knowledge(world);
  if (box_seen_at_.size() != s.boxes.size()) box_seen_at_.assign(s.boxes.size(), -1);
  box_seen_center_.resize(s.boxes.size());

  const bool have_previous_goals =
      previous_t_ >= 0 && previous_t_ == s.t - 1 && previous_goals_.size() == k.goals.size();
  k.goals_next = k.goals;
  if (have_previous_goals) {
    for (std::size_t i = 0; i < k.goals.size(); ++i) {
      k.goals_next[i] = k.goals[i] + (k.goals[i] - previous_goals_[i]);
    }
  }

  std::vector<std::uint8_t> seen_now(s.boxes.size(), 0);
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    if (k.active[i] == 0) continue;
    for (std::size_t b = 0; b < s.boxes.size(); ++b) {
      const Box now = s.boxes[b].shape();
      if (point_box_distance(s.robots[i], now) > range) continue;
      seen_now[b] = 1;
      const bool tracked = box_seen_at_[b] >= 0 && box_seen_at_[b] == s.t - 1;
      const Vec2 velocity = tracked ? Vec2(s.boxes[b].center - box_seen_center_[b]) : Vec2::Zero();
      k.visible[i].push_back({static_cast<int>(b), now, now.translated(velocity)});
    }
  }
  for (std::size_t b = 0; b < s.boxes.size(); ++b) {
    if (seen_now[b] == 0) continue;
    box_seen_at_[b] = s.t;
    box_seen_center_[b] = s.boxes[b].center;
  }
  previous_goals_ = k.goals;
  previous_t_ = s.t;
  return k;
}

Knowledge Perception::observe_oracle(const World& world) {
  Knowledge k = common_knowledge(world);
  k.goals_next.clear();
  for (MovingGoal g : world.state().goals) {
    advance_goal(g, world.config().width);
    k.goals_next.push_back(g.position);
  }
  return k;
}

}  // namespace swarmbench
