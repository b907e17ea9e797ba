// `swarmbench check ALGORITHM... | --all [--plugin PATH]`: the Optimizer contract
// (experiments/contract_check.hpp) as a command anyone can run on their optimizer.
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <thread>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "algorithms/registry.hpp"
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "experiments/contract_check.hpp"

namespace swarmbench::cli {
namespace {

// How long one algorithm's checks may take; the slowest shipped one needs about 1 s.
constexpr std::chrono::seconds watchdog{120};

}  // namespace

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
    // A minimize() that never returns (one that goes on asking after the budget is spent)
    // is a failure to report, not a hang: a watchdog ends the command.
    std::atomic<std::size_t> checked{0};
    // Stopped and joined when the command ends, however it ends.
    const std::jthread guard([&checked](const std::stop_token& stop) {
      std::size_t last = checked.load();
      auto since = std::chrono::steady_clock::now();
      while (!stop.stop_requested()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        if (checked.load() != last) {
          last = checked.load();
          since = std::chrono::steady_clock::now();
        } else if (std::chrono::steady_clock::now() - since > watchdog) {
          fmt::print("  FAIL  no answer in {} s: does minimize() return when the budget is spent "
                     "(Evaluator::remaining() == 0)?\n", std::chrono::duration_cast<std::chrono::seconds>(watchdog).count());
          std::fflush(stdout);
          fmt::print(stderr, "swarmbench: error: check: an algorithm did not return\n");
          std::_Exit(1);
        }
      }
    });
    for (const std::string& name : names) {
      const AlgorithmInfo& a = find_algorithm(name);
      fmt::print("{} ({}, {})\n", a.name, kind_name(a.kind), a.origin());
      std::fflush(stdout);
      const std::vector<ContractCheck> checks = check_contract(name);
      ++checked;
      for (const ContractCheck& c : checks) {
        fmt::print("  {}  {:<13} {}\n", c.passed ? "pass" : "FAIL", c.name, c.detail);
        failed += c.passed ? 0 : 1;
        ++total;
      }
      std::fflush(stdout);
    }
    fmt::print("check: {} of {} checks passed over {} algorithm{}\n", total - failed, total, names.size(),
               names.size() == 1 ? "" : "s");
    if (failed > 0) throw Error(fmt::format("check: {} of {} checks failed", failed, total));
    exit_code = 0;
  });
}

}  // namespace swarmbench::cli
