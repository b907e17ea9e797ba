// What a candidate that stays tabu should get, measured on the step problems
// (protocol §4, "the tabu operator"). Episodes of the paper's problems are driven by
// `aco` (no screen); at every `stride`-th step the same step problem is posed to each
// screened searcher under each rule of the tabu operator, at screen costs 0 and 1:
//   drop      the paper's: revisits are tabu, a candidate still tabu is dropped;
//   keep      revisits are tabu, a candidate still tabu is evaluated anyway;
//   hard      only the hard constraints are screened (revisits left to F), dropped;
//   hard+keep only the hard constraints, a candidate still tabu is evaluated.
// Each run's best F is compared with the best F any run found on that step (aco, pso
// and hbmo without a screen included). Printed per (searcher, rule, cost): the mean
// gap, the median gap, and the share of steps ending >= 1e4 above the best (a hard
// violation where a feasible move was found).
//   build/release/bench/tabu_rules [problems = 5,10,15,20,25] [runs = 2] [stride = 3]
#include <algorithm>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "algorithms/registry.hpp"
#include "core/evaluator.hpp"
#include "core/planner.hpp"
#include "core/step_problem.hpp"
#include "core/tabu.hpp"
#include "scenarios/paper_problems.hpp"

using namespace swarmbench;

namespace {

struct Rule {
  const char* name;
  double revisits;
  double keep;
};
const std::vector<Rule> rules{{"drop", 1, 0}, {"keep", 1, 1}, {"hard", 0, 0}, {"hard+keep", 0, 1}};

std::vector<int> parse_list(const char* text) {
  std::vector<int> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(std::atoi(item.c_str()));
  return out;
}

double best_f(const StepProblem& problem, std::size_t budget, double cost, const std::string& algo,
              const ParamValues& params, const Eigen::MatrixXd& warm, std::uint64_t seed) {
  Evaluator ev(problem, budget, cost);
  Rng rng(seed);
  make_optimizer(algo, params)->minimize(ev, warm, rng);
  return ev.best_f();
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<int> problems = parse_list(argc > 1 ? argv[1] : "5,10,15,20,25");
  const int runs = argc > 2 ? std::atoi(argv[2]) : 2;
  const int stride = argc > 3 ? std::atoi(argv[3]) : 3;
  const std::vector<std::string> searchers{"hbmo-tabu", "es-tabu", "random-tabu"};
  // key: searcher / rule / cost -> gaps per step
  std::map<std::string, std::vector<double>> gaps;
  std::vector<std::string> order;
  int steps = 0;
  for (const int p : problems) {
    for (int run = 1; run <= runs; ++run) {
      World world = seeded_world(paper_problem(p), 7, p, run);  // tuning worlds: master seed 7
      EpisodeOptions options;
      Planner planner(world, options);
      Perception perception;
      GlobalTabuList global(world.robot_count(), options.problem.memory);
      for (int i = 0; i < world.robot_count(); ++i) global.visit(i, world.state().robots[i]);
      auto driver = make_optimizer("aco");
      Rng drive_rng(static_cast<std::uint64_t>(100 * p + run));
      std::vector<double> previous(static_cast<std::size_t>(world.robot_count()), 0.0);
      while (!world.finished()) {
        const Knowledge k = perception.observe(world);
        if (k.t % stride == 0) {
          const std::vector<LocalTabuList> local = build_local_tabu(k);
          std::vector<int> active;
          for (int i = 0; i < world.robot_count(); ++i) {
            if (k.active[i] != 0) active.push_back(i);
          }
          const StepProblem problem({&world.config(), &options.problem, &k, &local, &global, active, k.robots});
          const std::size_t budget = 80 * active.size();
          Eigen::MatrixXd warm = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(active.size()), 2);
          std::map<std::string, double> f;
          const auto seed = static_cast<std::uint64_t>(1000 * p + 10 * run + k.t);
          for (const char* ref : {"aco", "pso", "hbmo"}) f[ref] = best_f(problem, budget, 1, ref, {}, warm, seed);
          for (const auto& s : searchers) {
            for (const Rule& r : rules) {
              for (const double cost : {0.0, 1.0}) {
                const std::string key = fmt::format("{:<12} {:<10} {:>4}", s, r.name, cost);
                f[key] = best_f(problem, budget, cost, s, {{"tabu_revisits", r.revisits}, {"tabu_keep", r.keep}},
                                warm, seed);
              }
            }
          }
          double best = f.begin()->second;
          for (const auto& [key, value] : f) best = std::min(best, value);
          for (const auto& [key, value] : f) {
            if (!gaps.contains(key)) order.push_back(key);
            gaps[key].push_back(value - best);
          }
          ++steps;
        }
        const StepPlan plan = planner.plan(world, *driver, drive_rng);
        world.advance(plan.next);
        planner.record(world);
        for (int i = 0; i < world.robot_count(); ++i) global.visit(i, world.state().robots[i]);
      }
      fmt::print(stderr, "problem {} run {}: {} steps sampled so far\n", p, run, steps);
    }
  }
  fmt::print("{} step problems (problems {}, runs 1..{}, every {}th step, master seed 7)\n", steps,
             fmt::join(problems, ","), runs, stride);
  fmt::print("{:<29} {:>12} {:>12} {:>12}\n", "searcher     rule       cost", "mean gap", "median gap",
             ">= 1e4 gap");
  std::sort(order.begin(), order.end());
  for (const auto& key : order) {
    std::vector<double> g = gaps[key];
    double sum = 0.0;
    int hard = 0;
    for (const double x : g) {
      sum += x;
      hard += x >= 1e4 ? 1 : 0;
    }
    std::nth_element(g.begin(), g.begin() + static_cast<std::ptrdiff_t>(g.size() / 2), g.end());
    fmt::print("{:<29} {:>12.1f} {:>12.2f} {:>11.1f}%\n", key, sum / static_cast<double>(g.size()), g[g.size() / 2],
               100.0 * hard / static_cast<double>(g.size()));
  }
}
