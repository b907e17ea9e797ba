// `swarmbench check ALGORITHM... | --all [--plugin PATH]`: the Optimizer contract
// (experiments/contract_check.hpp) as a command anyone can run on their optimizer.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "algorithms/registry.hpp"
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "experiments/contract_check.hpp"

namespace swarmbench::cli {

void add_check(CLI::App& app, int& exit_code) {
  struct Flags {
    std::vector<std::string> names;
    bool all = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand("check", "Check algorithms against the Optimizer contract (budget, determinism, "
                                              "warm start and bounds, check_budget)");
  add_plugin_option(sub);
  auto* given = sub->add_option("algorithm", f->names, "Registered algorithms (see `swarmbench algorithms`)");
  sub->add_flag("--all", f->all, "Check every registered algorithm, plugins' included")->excludes(given);
  sub->callback([f, &exit_code] {
    std::vector<std::string> names = f->names;
    if (f->all) {
      for (const AlgorithmInfo& a : algorithms()) names.push_back(a.name);
    }
    if (names.empty()) throw Error("check: give an algorithm or --all");
    for (const std::string& name : names) find_algorithm(name);  // every name known before any work
    std::size_t failed = 0;
    std::size_t total = 0;
    for (const std::string& name : names) {
      const AlgorithmInfo& a = find_algorithm(name);
      fmt::print("{} ({}, {})\n", a.name, kind_name(a.kind), a.origin());
      std::fflush(stdout);
      for (const ContractCheck& c : check_contract(name)) {
        fmt::print("  {}  {:<13} {}\n", c.passed ? "pass" : "FAIL", c.name, c.detail);
        failed += c.passed ? 0 : 1;
        ++total;
      }
      std::fflush(stdout);
    }
    fmt::print("check: {} of {} checks passed over {} algorithms\n", total - failed, total, names.size());
    if (failed > 0) throw Error(fmt::format("check: {} of {} checks failed", failed, total));
    exit_code = 0;
  });
}

}  // namespace swarmbench::cli
