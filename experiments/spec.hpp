#pragma once
// Experiment specs: a TOML file that names worlds, algorithms, runs and seeds, with any
// setting given as a list (or a range) to sweep it. docs/experiments.md is the format.
//
// A spec expands to conditions (one world setting: the problem, the scenario
// parameters, the planner's parameters and mode) times algorithm variants (one
// algorithm with one value for each of its parameters) times runs. Lists expand to their
// Cartesian product, except keys named together in a `zip` group, which vary in step.
// Task ids are dense, 0 .. task_count()-1, ordered so the variants of one (condition,
// run) are adjacent; every task is a pure function of the spec and its id (paired
// design: all variants of a (condition, run) face the identical world).
//
// The canonical form (2) gives runs, master seed, every default resolved and each axis
// with its values (a paper problem with the sizes it stands for); it determines every
// task, and its hash identifies the experiment, so a database made by another spec, or
// by code whose defaults changed, is refused.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/params.hpp"
#include "core/numerics.hpp"
#include "core/planner.hpp"
#include "scenarios/generator.hpp"

namespace swarmbench {

struct Condition {
  int problem = 0;  // the paper's number, or 0 for an explicit world (seeds, §8)
  ScenarioParams scenario;
  EpisodeOptions episode;
  // Robots per 500 x 500 (`density`), if set: the width is then 500 sqrt(n / density),
  // so worlds of any n keep the paper's problem-25 crowding when density = 25.
  std::optional<double> density;
  std::string label;      // "problem=7" or "robots=5 obstacles=5 speed=4"
  std::string canonical;  // every setting, resolved
};

struct AlgorithmVariant {
  std::string algorithm;
  ParamValues params;  // only the values the spec sets; defaults are implied
  std::string label;   // "hbmo-tabu" or "hbmo-tabu alpha=0.8 gamma=0.9"
};

struct Task {
  std::size_t id = 0;
  std::size_t condition = 0;
  std::size_t variant = 0;
  int run = 1;  // 1..runs
};

struct SpecExpansion;  // the spec's grids (spec_expansion.hpp)

struct ExperimentSpec {
  std::string name;
  std::string description;
  std::string source;  // file name, for messages
  std::string text;    // the spec as written
  // `plugins = [...]`, as written: the shared libraries whose algorithms the spec names.
  // Not in the canonical form: a plugin is identified by its algorithms' names and
  // parameters, and each run records the plugin's name, version and file hash.
  std::vector<std::string> plugins;
  int runs = 5;
  std::uint64_t master_seed = 1;
  bool pooled_table = false;  // `table = "pooled"`: print means over problems (presentation only)
  // [record] convergence_every = N: trace the step problems of steps 0, N, 2N, ... of
  // every searcher's episode, solved by it and by each other searcher of the spec
  // (docs/protocol.md, "Anytime traces"); 0, the default: off.
  int convergence_every = 0;
  // `numerics = N`: the core's arithmetic version (core/numerics.hpp), in the hash when
  // not 1, so a database always replays under the numerics it was made with. A spec
  // stored before the key existed (numerics 1) names none: see at_numerics.
  Numerics numerics = default_numerics;
  bool numerics_given = false;  // the key was written
  std::string canonical;  // what the hash covers: defaults resolved, then the axes
  std::string hash;       // 16 hex digits of FNV-1a 64 over `canonical`
  std::shared_ptr<const SpecExpansion> expansion;

  // Conditions, variants and tasks are computed on demand from the spec's axes, never
  // stored, so memory grows with the axes, not with their product. Each throws
  // std::out_of_range beyond its count.
  std::size_t condition_count() const;
  Condition condition(std::size_t i) const;
  std::size_t variant_count() const;
  AlgorithmVariant variant(std::size_t i) const;
  const std::string& variant_algorithm(std::size_t i) const;  // cheaper than variant(i).algorithm
  std::size_t task_count() const { return condition_count() * variant_count() * static_cast<std::size_t>(runs); }
  Task task(std::size_t id) const;
};

// Parses and validates every condition and variant (one at a time); throws
// Error("spec <source>:<line>:<col>: <field>: <what>"). Refuses more than `max_tasks`
// tasks before it expands anything (the fuzzer lowers it, so that its timeout finds
// hangs rather than large valid sweeps).
inline constexpr std::size_t default_max_tasks = 10'000'000;
// With `plugin_base`, the spec's plugins are loaded (relative paths from that folder)
// before its algorithms are read; without, they must be loaded already (replay of a
// stored spec, the fuzzer).
ExperimentSpec parse_spec(const std::string& text, const std::string& source,
                          std::size_t max_tasks = default_max_tasks,
                          const std::filesystem::path* plugin_base = nullptr);
// A spec file; its plugins are loaded relative to its folder.
ExperimentSpec load_spec(const std::string& path);
// `spec` at numerics `n`, its canonical form and hash recomputed: how a database stored
// before numerics 2 became the default (its spec names no numerics) is read back.
ExperimentSpec at_numerics(ExperimentSpec spec, Numerics n);

// One setting a spec's [world] or [planner] table takes, for `swarmbench settings` and
// docs/settings.md.
struct SettingInfo {
  std::string table;         // "world" or "planner"
  std::string key;           // "robot_radius"
  std::string default_text;  // "5", "unset"
  std::string allowed;       // "(0, width / 4]"
  std::string meaning;
};
std::vector<SettingInfo> spec_settings_reference();

// The specs shipped in experiments/specs/, compiled into the binary.
std::vector<std::string> shipped_spec_names();
// Throws Error("reproduce: unknown spec 'x'; did you mean 'y'? shipped: ...").
ExperimentSpec shipped_spec(const std::string& name);

}  // namespace swarmbench
