#include <fmt/format.h>

#include "algorithms/registry.hpp"
#include "cli/commands.hpp"
#include "experiments/spec.hpp"
#include "scenarios/paper_problems.hpp"

namespace swarmbench::cli {

void add_listings(CLI::App& app) {
  CLI::App* algos = app.add_subcommand("algorithms", "List the registered algorithms");
  add_plugin_option(algos);
  algos->callback([] {
    for (const auto& a : algorithms()) {
      fmt::print("{}  ({}{})\n  {}\n", a.name, kind_name(a.kind), a.plugin.empty() ? "" : ", " + a.origin(),
                 a.description);
      for (const auto& p : a.params) {
        fmt::print("    {:<17} {:<9} {:<24} {}\n", p.name, p.value_text(p.default_value), p.range_text(),
                   p.description);
      }
    }
  });
  CLI::App* specs = app.add_subcommand("specs", "List the shipped experiment specs (swarmbench reproduce NAME)");
  specs->callback([] {
    for (const auto& name : shipped_spec_names()) {
      const ExperimentSpec s = shipped_spec(name);
      fmt::print("{:<15} {:>6} runs  {}\n", name, s.task_count(), s.description);
    }
  });
  CLI::App* problems = app.add_subcommand("problems", "List the paper's 25 problems (Table 1)");
  problems->callback([] {
    fmt::print("problem  robots  obstacles  speed\n");
    for (int p = 1; p <= paper_problem_count; ++p) {
      const ScenarioParams s = paper_problem(p);
      fmt::print("{:>7}  {:>6}  {:>9}  {:>5}\n", p, s.robots, s.obstacles, s.world.robot_speed);
    }
  });
}

}  // namespace swarmbench::cli
