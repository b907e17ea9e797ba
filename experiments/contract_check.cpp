#include "experiments/contract_check.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <thread>

#include <fmt/format.h>

#include "algorithms/registry.hpp"
#include "core/episode.hpp"
#include "core/error.hpp"
#include "experiments/run_columns.hpp"
#include "experiments/runner.hpp"
#include "experiments/spec.hpp"
#include "scenarios/paper_problems.hpp"
#include "scenarios/standard_functions.hpp"

namespace swarmbench {
namespace {

// A standard function (fenced: with a tabu screen) that counts and checks what it is
// asked, independently of the Evaluator's own bookkeeping.
class Witness final : public Objective {
 public:
  Witness(int d, bool fenced) : plain_(StandardFunction::Kind::rastrigin, d), fenced_(plain_), screened_(fenced) {}
  int dimension() const override { return plain_.dimension(); }
  Eigen::VectorXd lower_bounds() const override { return plain_.lower_bounds(); }
  Eigen::VectorXd upper_bounds() const override { return plain_.upper_bounds(); }
  void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> f) const override {
    for (Eigen::Index j = 0; j < X.cols(); ++j) {
      if (first.size() < 4) first.emplace_back(X.col(j));
      const bool inside = (X.col(j).array() >= lower_bounds().array()).all() &&
                          (X.col(j).array() <= upper_bounds().array()).all();
      outside += inside ? 0U : 1U;
    }
    evaluations += static_cast<std::size_t>(X.cols());
    if (screened_) {
      fenced_.evaluate(X, f);
    } else {
      plain_.evaluate(X, f);
    }
  }
  bool has_tabu_screen() const override { return screened_; }
  bool is_tabu(const Eigen::Ref<const Eigen::VectorXd>& x, std::vector<std::uint8_t>* culprits,
               ScreenScope scope) const override {
    ++screens;
    return fenced_.is_tabu(x, culprits, scope);
  }

  mutable std::size_t evaluations = 0;
  mutable std::size_t screens = 0;
  mutable std::size_t outside = 0;
  mutable std::vector<Eigen::VectorXd> first;

 private:
  StandardFunction plain_;
  FencedFunction fenced_;
  bool screened_;
};

struct Outcome {
  std::size_t cases = 0;
  std::string failure;  // the first
  void fail(std::string what) {
    if (failure.empty()) failure = std::move(what);
  }
};

ContractCheck verdict(std::string name, const Outcome& o, const std::string& passed) {
  return {std::move(name), o.failure.empty(), o.failure.empty() ? passed : o.failure};
}

// Runs `body`, turning anything it throws into a failure of the case.
void guarded(Outcome& o, const std::string& what, const std::function<void()>& body) {
  ++o.cases;
  try {
    body();
  } catch (const std::exception& e) {
    o.fail(fmt::format("{}: threw: {}", what, e.what()));
  }
}

Eigen::MatrixXd warm_start(int d) {
  Eigen::MatrixXd w(d, 2);
  w.col(0).setConstant(0.25);
  w.col(1).setConstant(-1.75);
  return w;
}

ContractCheck budget_check(const AlgorithmInfo& a) {
  Outcome o;
  for (const double cost : {0.0, 1.0}) {
    for (const int d : {1, 5, 25}) {
      for (const bool fenced : {false, true}) {
        for (const std::size_t budget : {std::size_t{7}, std::size_t{80}, std::size_t{400}}) {
          const std::string what = fmt::format("d = {}, budget {}, screen_cost {}{}", d, budget, cost, fenced ? ", screened" : "");
          guarded(o, what, [&] {
            const OptimizerPtr opt = make_optimizer(a.name);
            try {
              opt->check_budget(budget);
            } catch (const Error&) {
              return;  // refused: the check_budget check looks at refusals
            }
            Witness fn(d, fenced);
            Evaluator ev(fn, budget, cost);
            Rng rng(11);
            opt->minimize(ev, warm_start(d), rng);
            const double charged = static_cast<double>(fn.evaluations) + cost * static_cast<double>(fn.screens);
            if (charged > static_cast<double>(budget)) {
              o.fail(fmt::format("{}: charged {} > budget", what, charged));
            }
          });
        }
      }
    }
    for (const int problem : {3, 13}) {
      for (const PlanningMode mode : {PlanningMode::centralized, PlanningMode::decentralized}) {
        const std::string what = fmt::format("paper problem {}, {}, screen_cost {}", problem,
                                             mode == PlanningMode::centralized ? "centralized" : "decentralized", cost);
        guarded(o, what, [&] {
          ScenarioParams params = paper_problem(problem);
          params.world.horizon = 10;
          EpisodeOptions options;
          options.mode = mode;
          options.problem.screen_cost = cost;
          Rng rng(3);
          const Recording rec = run_episode(seeded_world(params, 1, problem, 1), *make_optimizer(a.name), options, rng);
          for (int t = 0; t < rec.steps(); ++t) {
            std::size_t active = 0;
            for (const auto c : rec.frames[t].captured) active += c == 0 ? 1 : 0;
            const double charged = static_cast<double>(rec.evaluations[t]) + cost * static_cast<double>(rec.screens[t]);
            if (charged > static_cast<double>(options.problem.budget_per_robot * active)) {
              o.fail(fmt::format("{}: step {} charged {} > budget {}", what, t, charged,
                                 options.problem.budget_per_robot * active));
            }
          }
        });
      }
    }
  }
  return verdict("budget", o, fmt::format("never exceeded at screen_cost 0 and 1 ({} cases)", o.cases));
}

// Every reproducible value of a small experiment's tasks, computed on `threads` threads.
std::vector<std::vector<std::pair<std::string, double>>> task_values(const ExperimentSpec& spec, int threads) {
  std::vector<std::vector<std::pair<std::string, double>>> out(spec.task_count());
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&] {
      try {
        for (std::size_t id = next++; id < out.size(); id = next++) out[id] = reproducible_run_values(run_task(spec, id, false));
      } catch (...) {
        error = std::current_exception();
      }
    });
  }
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return out;
}

ContractCheck determinism_check(const AlgorithmInfo& a) {
  Outcome o;
  if (a.kind == AlgorithmKind::searcher) {
    guarded(o, "same seed", [&] {
      Witness fn1(5, true), fn2(5, true);
      Evaluator e1(fn1, 200), e2(fn2, 200);
      Rng r1(5), r2(5);
      make_optimizer(a.name)->minimize(e1, warm_start(5), r1);
      make_optimizer(a.name)->minimize(e2, warm_start(5), r2);
      if (e1.best_x() != e2.best_x() || e1.used() != e2.used() || e1.screened() != e2.screened()) {
        o.fail("the same seed gave another answer");
      }
    });
  }
  guarded(o, "1 and 2 threads", [&] {
    const ExperimentSpec spec = parse_spec(fmt::format("name = \"check\"\nruns = 2\n[world]\npaper_problem = [3, 13]\n"
                                                       "horizon = 12\n[[algorithms]]\nname = \"{}\"\n",
                                                       a.name),
                                           "check");
    const auto one = task_values(spec, 1);
    const auto two = task_values(spec, 2);
    const auto same_run = [](const auto& run1, const auto& run2) {
      return std::equal(run1.begin(), run1.end(), run2.begin(), run2.end(), [](const auto& x, const auto& y) {
        return x.first == y.first && same_bits(x.second, y.second);
      });
    };
    if (!std::equal(one.begin(), one.end(), two.begin(), two.end(), same_run)) {
      o.fail("tasks run on 1 and on 2 threads differ");
    }
  });
  return verdict("determinism", o,
                 a.kind == AlgorithmKind::searcher ? "same seed, same answer; 1 and 2 threads agree bit for bit"
                                                   : "1 and 2 threads agree bit for bit");
}

ContractCheck warm_start_check(const AlgorithmInfo& a) {
  Outcome o;
  for (const int d : {1, 5, 25}) {
    const std::string what = fmt::format("d = {}", d);
    guarded(o, what, [&] {
      Witness fn(d, true);
      Evaluator ev(fn, 80, 1.0);
      Rng rng(7);
      const Eigen::MatrixXd warm = warm_start(d);
      make_optimizer(a.name)->minimize(ev, warm, rng);
      for (Eigen::Index j = 0; j < warm.cols(); ++j) {
        if (static_cast<std::size_t>(j) >= fn.first.size() || fn.first[static_cast<std::size_t>(j)] != warm.col(j)) {
          o.fail(fmt::format("{}: warm-start column {} was not the {} candidate evaluated", what, j, j == 0 ? "first" : "second"));
        }
      }
      if (fn.outside > 0) o.fail(fmt::format("{}: {} candidates outside the bounds", what, fn.outside));
    });
  }
  return verdict("warm start", o, "evaluated first; every candidate inside the bounds");
}

ContractCheck check_budget_check(const AlgorithmInfo& a) {
  Outcome o;
  std::vector<ParamValues> settings{{}};
  for (const ParamSpec& p : a.params) {
    if (p.kind == ParamKind::integer && p.range.hi > 1) settings.push_back({{p.name, std::min(p.range.hi, 10000.0)}});
  }
  std::size_t refused = 0;
  for (const ParamValues& s : settings) {
    for (const std::size_t budget : {1, 2, 5, 10, 20, 40, 80}) {
      std::string what = fmt::format("budget {}", budget);
      for (const auto& [name, value] : s) what += fmt::format(", {} = {}", name, value);
      guarded(o, what, [&] {
        OptimizerPtr opt;
        try {
          opt = make_optimizer(a.name, s);
          opt->check_budget(budget);
        } catch (const Error& e) {
          ++refused;
          const std::string m = e.what();
          if (m.rfind(a.name + ".", 0) != 0 || m.find("allowed") == std::string::npos) {
            o.fail(fmt::format("{}: refused without naming the parameter and its allowed range: {}", what, m));
          }
          return;
        }
        Witness fn(5, false);
        Evaluator ev(fn, budget, 1.0);
        Rng rng(2);
        opt->minimize(ev, warm_start(5), rng);
        if (!ev.has_best()) o.fail(fmt::format("{}: accepted, but evaluated nothing", what));
      });
    }
  }
  return verdict("check_budget", o,
                 fmt::format("every accepted setting runs, {} refusals name their parameter ({} cases)", refused, o.cases));
}

ParamValues built_parameters(const AlgorithmInfo& a, const ParamValues& given) {
  return a.kind == AlgorithmKind::searcher ? make_optimizer(a.name, given)->parameters()
                                           : make_policy(a.name, given)->parameters();
}

// An admissible value other than the default: half of it, else one less (integers),
// else the middle of the range.
double other_value(const ParamSpec& p) {
  const double d = p.default_value;
  if (p.kind != ParamKind::real) return p.admits(d - 1) ? d - 1 : d + 1;
  if (d != 0.0 && p.admits(0.5 * d)) return 0.5 * d;
  return 0.5 * (p.range.lo + p.range.hi);
}

ContractCheck parameters_check(const AlgorithmInfo& a) {
  Outcome o;
  ParamValues defaults;
  for (const ParamSpec& p : a.params) defaults[p.name] = p.default_value;
  guarded(o, "defaults", [&] {
    if (built_parameters(a, {}) != defaults) {
      o.fail("built with its listed defaults, parameters() reports other values (return your declaration's "
             "read(settings))");
    }
  });
  for (const ParamSpec& p : a.params) {
    const double v = other_value(p);
    guarded(o, fmt::format("{} = {}", p.name, v), [&] {
      ParamValues expected = defaults;
      expected[p.name] = v;
      if (!p.admits(v) || built_parameters(a, {{p.name, v}}) != expected) {
        o.fail(fmt::format("{} = {} does not reach the built {}", p.name, p.value_text(v), kind_name(a.kind)));
      }
    });
  }
  return verdict("parameters", o, fmt::format("runs with the {} parameters it lists, each one settable", a.params.size()));
}

}  // namespace

ContractCheck check_parameters(const std::string& algorithm) { return parameters_check(find_algorithm(algorithm)); }

std::vector<ContractCheck> check_contract(const std::string& algorithm) {
  const AlgorithmInfo& a = find_algorithm(algorithm);
  if (a.kind != AlgorithmKind::searcher) return {parameters_check(a), determinism_check(a)};
  return {parameters_check(a), budget_check(a), determinism_check(a), warm_start_check(a), check_budget_check(a)};
}

}  // namespace swarmbench
