#include "core/tabu.hpp"

#include "core/error.hpp"

namespace swarmbench {

std::vector<LocalTabuList> build_local_tabu(const Knowledge& knowledge) {
  std::vector<LocalTabuList> lists(knowledge.visible.size());
  for (std::size_t i = 0; i < lists.size(); ++i) {
    for (const ObservedBox& box : knowledge.visible[i]) {
      lists[i].regions.push_back(box.now);
      lists[i].regions.push_back(box.next);
    }
  }
  return lists;
}

GlobalTabuList::GlobalTabuList(int robots, int memory)
    : memory_(static_cast<int>(require_in_range("problem.memory", memory, 0, 1000))),
      visited_(static_cast<std::size_t>(robots)) {}

void GlobalTabuList::visit(int robot, const Vec2& position) {
  if (memory_ == 0) return;
  auto& list = visited_.at(static_cast<std::size_t>(robot));
  if (static_cast<int>(list.size()) == memory_) list.erase(list.begin());
  list.push_back(position);
}

std::span<const Vec2> GlobalTabuList::visited(int robot) const {
  return visited_.at(static_cast<std::size_t>(robot));
}

}  // namespace swarmbench
