#include "experiments/store_rows.hpp"

#include <chrono>
#include <cstdint>
#include <ctime>

#include <fmt/format.h>

#include "algorithms/registry.hpp"
#include "core/random.hpp"
#include "experiments/store.hpp"
#include "swarmbench/version.hpp"

namespace swarmbench::store_rows {
namespace {

std::string hex(std::uint64_t v) { return fmt::format("{:016x}", v); }

}  // namespace

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}Z", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                     tm.tm_hour, tm.tm_min, tm.tm_sec);
}

std::string params_json(const ParamValues& params) {
  std::string s = "{";
  for (const auto& [name, value] : params) s += fmt::format("{}\"{}\": {}", s.size() > 1 ? ", " : "", name, value);
  return s + "}";
}

void insert_experiment(sql::Database& db, const ExperimentSpec& spec, const std::string& created_utc) {
  sql::Statement e(db, "INSERT INTO experiment VALUES (1, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  e.bind(1, spec.name).bind(2, spec.description).bind(3, spec.hash).bind(4, spec.text).bind(5, spec.canonical);
  e.bind(6, std::int64_t{spec.runs}).bind(7, std::to_string(spec.master_seed)).bind(8, created_utc);
  e.bind(9, std::string(build_info::version)).bind(10, std::string(build_info::git_describe));
  e.bind(11, std::string(build_info::compiler)).bind(12, std::string(build_info::build_type)).bind(13, host_name());
  e.run();
}

void insert_conditions_and_tasks(sql::Database& db, const ExperimentSpec& spec) {
  sql::Statement c(db, "INSERT INTO conditions VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  sql::Statement t(db, "INSERT INTO tasks VALUES (?, ?, ?, ?, ?, ?)");
  const std::size_t variants = spec.variant_count();
  const auto runs = static_cast<std::size_t>(spec.runs);
  std::size_t id = 0;
  for (std::size_t i = 0; i < spec.condition_count(); ++i) {
    const Condition k = spec.condition(i);
    c.bind(1, static_cast<std::int64_t>(i)).bind(2, k.label).bind(3, std::int64_t{k.problem});
    c.bind(4, std::int64_t{k.scenario.robots}).bind(5, std::int64_t{k.scenario.obstacles});
    c.bind(6, k.scenario.world.robot_speed).bind(7, std::int64_t{k.scenario.world.horizon});
    c.bind(8, k.scenario.world.width);
    c.bind(9, std::string(k.episode.mode == PlanningMode::centralized ? "centralized" : "decentralized"));
    c.bind(10, std::int64_t{k.episode.problem.budget_per_robot});
    c.bind(11, k.episode.problem.screen_cost).bind(12, k.canonical);
    c.run();
    const auto problem = static_cast<std::uint64_t>(k.problem);
    for (std::size_t run = 1; run <= runs; ++run) {
      const std::uint64_t world = world_seed(spec.master_seed, problem, run);
      for (std::size_t v = 0; v < variants; ++v, ++id) {
        t.bind(1, static_cast<std::int64_t>(id)).bind(2, static_cast<std::int64_t>(i));
        t.bind(3, static_cast<std::int64_t>(v)).bind(4, static_cast<std::int64_t>(run)).bind(5, hex(world));
        t.bind(6, hex(optimizer_seed(spec.master_seed, problem, run, spec.variant_algorithm(v))));
        t.run();
      }
    }
  }
}

void insert_variants(sql::Database& db, const ExperimentSpec& spec) {
  sql::Statement v(db, "INSERT INTO variants VALUES (?, ?, ?, ?)");
  sql::Statement vp(db, "INSERT INTO variant_params VALUES (?, ?, ?)");
  for (std::size_t i = 0; i < spec.variant_count(); ++i) {
    const AlgorithmVariant var = spec.variant(i);
    v.bind(1, static_cast<std::int64_t>(i)).bind(2, var.algorithm).bind(3, var.label);
    const ParamValues resolved = resolved_params(var.algorithm, var.params);
    v.bind(4, params_json(resolved)).run();
    for (const auto& [name, value] : resolved) {
      vp.bind(1, static_cast<std::int64_t>(i)).bind(2, name).bind(3, value).run();
    }
  }
}

}  // namespace swarmbench::store_rows
