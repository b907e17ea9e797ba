#pragma once
// Scenario files: one world at t = 0 in TOML, human-readable and exact (every number
// is written in the shortest form that reads back to the same double), so a saved
// scenario replays the identical episode. The format is documented in
// docs/scenario-format.md.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "core/world.hpp"

namespace swarmbench {

struct ScenarioProvenance {  // informational; not needed to replay
  int problem = 0;
  int run = 0;
  std::uint64_t master_seed = 0;
  std::uint64_t world_seed = 0;
};

std::string scenario_to_toml(const World& world, const std::optional<ScenarioProvenance>& from);

// Atomic: the file appears whole or not at all.
void save_scenario(const World& world, const std::optional<ScenarioProvenance>& from,
                   const std::filesystem::path& path);

// Throws Error naming the file, and the line and column or the field, on any defect.
World scenario_from_toml(const std::string& text, const std::string& source_name);
World load_scenario(const std::filesystem::path& path);

}  // namespace swarmbench
