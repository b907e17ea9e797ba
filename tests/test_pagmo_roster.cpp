// The pagmo-* searchers (algorithms/pagmo_roster.hpp), every one: the budget is a hard
// limit and is spent, runs replay from the Rng, the warm start comes first and nothing
// leaves the box, populations that cannot fit are refused, every admissible parameter
// value is one pagmo accepts, and each beats random search on the sphere.
#include <algorithm>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "algorithms/registry.hpp"
#include "core/error.hpp"
#include "core/evaluator.hpp"
#include "scenarios/standard_functions.hpp"

namespace swarmbench {
namespace {

using Kind = StandardFunction::Kind;

std::vector<std::string> pagmo_names() {
  std::vector<std::string> names;
  for (const auto& a : algorithms()) {
    if (a.name.starts_with("pagmo-")) names.push_back(a.name);
  }
  return names;
}

// A standard function that records every candidate it is asked, in order, and the thread
// that asked.
class Recording final : public Objective {
 public:
  Recording(Kind kind, int d) : fn_(kind, d) {}
  int dimension() const override { return fn_.dimension(); }
  Eigen::VectorXd lower_bounds() const override { return fn_.lower_bounds(); }
  Eigen::VectorXd upper_bounds() const override { return fn_.upper_bounds(); }
  void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> f) const override {
    fn_.evaluate(X, f);
    for (Eigen::Index j = 0; j < X.cols(); ++j) seen.push_back(X.col(j));
    threads.push_back(std::this_thread::get_id());
  }
  mutable std::vector<Eigen::VectorXd> seen;
  mutable std::vector<std::thread::id> threads;

 private:
  StandardFunction fn_;
};

// Two candidates, as a step's warm start has (protocol §3), both poor: away from the
// optima and from the steps a compass search would take from them.
Eigen::MatrixXd warm_start(const Objective& fn) {
  const Eigen::VectorXd lo = fn.lower_bounds();
  const Eigen::VectorXd width = fn.upper_bounds() - lo;
  Eigen::MatrixXd warm(fn.dimension(), 2);
  warm.col(0) = lo + 0.77 * width;
  warm.col(1) = lo + 0.13 * width;
  return warm;
}

TEST(PagmoRoster, EveryPagmoAlgorithmIsASearcher) {
  const std::vector<std::string> expected{"sade", "de",  "de1220",     "cmaes",      "xnes",
                                          "pso",  "pso_gen", "gaco",   "bee_colony", "sga",
                                          "sea",  "simulated_annealing", "ihs", "compass_search", "gwo"};
  ASSERT_EQ(pagmo_names().size(), expected.size());
  for (const auto& name : expected) {
    const AlgorithmInfo& a = find_algorithm("pagmo-" + name);
    EXPECT_EQ(a.kind, AlgorithmKind::searcher) << a.name;
    EXPECT_NE(a.description.find("no tabu screen"), std::string::npos) << a.name;
    EXPECT_EQ(make_optimizer(a.name)->name(), a.name);
  }
}

TEST(PagmoRoster, TheBudgetIsNeverExceededAndIsSpent) {
  for (const auto& name : pagmo_names()) {
    for (const Kind kind : {Kind::sphere, Kind::rastrigin}) {  // the sphere converges: pagmo ends early
      for (const int d : {1, 5, 25}) {
        for (const std::size_t budget : {80U, 400U, 2000U}) {
          for (const double cost : {0.0, 1.0}) {
            const Recording fn(kind, d);
            Evaluator ev(fn, budget, cost);
            Rng rng(11);
            make_optimizer(name)->minimize(ev, warm_start(fn), rng);
            EXPECT_EQ(ev.used(), budget) << name << ", d " << d << ", budget " << budget << ", cost " << cost;
            EXPECT_EQ(fn.seen.size(), ev.used()) << name;
            EXPECT_EQ(ev.screened(), 0U) << name;
          }
        }
      }
    }
  }
}

std::pair<Eigen::VectorXd, std::size_t> run(const std::string& name, std::uint64_t seed) {
  const StandardFunction fn(Kind::rastrigin, 5);
  Evaluator ev(fn, 400);
  Rng rng(seed);
  make_optimizer(name)->minimize(ev, warm_start(fn), rng);
  return {ev.best_x(), ev.used()};
}

TEST(PagmoRoster, TheSameSeedReplaysBitForBitAnotherSeedSearchesElsewhere) {
  for (const auto& name : pagmo_names()) {
    const auto a = run(name, 77);
    const auto b = run(name, 77);
    EXPECT_EQ(a.first, b.first) << name;
    EXPECT_EQ(a.second, b.second) << name;
    EXPECT_NE(a.first, run(name, 78).first) << name;
  }
}

TEST(PagmoRoster, TheWarmStartComesFirstAndEveryCandidateIsInTheBox) {
  for (const auto& name : pagmo_names()) {
    for (const auto& [kind, d] : {std::pair{Kind::rosenbrock, 5}, std::pair{Kind::sphere, 25}}) {
      const Recording fn(kind, d);  // rosenbrock's box, [-5, 10], is not centred on 0
      Evaluator ev(fn, 2000);
      Rng rng(5);
      const Eigen::MatrixXd warm = warm_start(fn);
      make_optimizer(name)->minimize(ev, warm, rng);
      ASSERT_GE(fn.seen.size(), 2U) << name;
      EXPECT_EQ(fn.seen[0], warm.col(0)) << name;
      EXPECT_EQ(fn.seen[1], warm.col(1)) << name;
      for (const auto& x : fn.seen) {
        ASSERT_TRUE((x.array() >= fn.lower_bounds().array()).all() && (x.array() <= fn.upper_bounds().array()).all())
            << name << ": " << x.transpose();
      }
      // pagmo evaluates on the calling thread only (no island, no batch evaluator).
      for (const auto& t : fn.threads) ASSERT_EQ(t, std::this_thread::get_id()) << name;
    }
  }
}

TEST(PagmoRoster, PopulationsLargerThanTheBudgetAreRefused) {
  for (const auto& name : pagmo_names()) {
    EXPECT_NO_THROW(make_optimizer(name)->check_budget(80)) << name;
    try {
      make_optimizer(name, {{"population", 100}})->check_budget(80);
      ADD_FAILURE() << name;
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.find(name + ".population: 100 is out of range for a budget of 80 evaluations; allowed ["), 0U) << m;
      EXPECT_NE(m.find(", 80]"), std::string::npos) << m;
    }
  }
}

// The ends of every declared range (the nearest admissible value at an open end) are
// values pagmo accepts: the search runs and spends its budget, or our constructor refuses
// a relation between parameters with an Error. pagmo's own refusal (std::invalid_argument)
// would escape as neither.
TEST(PagmoRoster, EveryAdmissibleValueIsOnePagmoAccepts) {
  for (const auto& name : pagmo_names()) {
    for (const ParamSpec& p : find_algorithm(name).params) {
      const double lo = p.range.lo_open ? std::nextafter(p.range.lo, p.range.hi) : p.range.lo;
      const double hi = p.range.hi_open ? std::nextafter(p.range.hi, p.range.lo) : p.range.hi;
      for (const double v : {lo, hi}) {
        const ParamValues given{{p.name, p.kind == ParamKind::real ? v : std::round(v)}};
        if (!p.admits(given.at(p.name))) continue;  // an integer range's open end
        OptimizerPtr opt;
        try {
          opt = make_optimizer(name, given);
        } catch (const Error&) {
          continue;  // a relation refused, with its reason
        }
        const StandardFunction fn(Kind::sphere, 3);
        const std::size_t population = p.name == "population" ? static_cast<std::size_t>(v) : 20;
        Evaluator ev(fn, population + 300);
        Rng rng(3);
        EXPECT_NO_THROW(opt->minimize(ev, warm_start(fn), rng)) << name << "." << p.name << " = " << v;
        EXPECT_EQ(ev.remaining(), 0U) << name << "." << p.name << " = " << v;
      }
    }
  }
}

double median_best(const std::string& name) {
  std::vector<double> best;
  const StandardFunction fn(Kind::sphere, 5);
  for (std::uint64_t seed = 1; seed <= 15; ++seed) {
    Evaluator ev(fn, 2000);
    Rng rng(seed);
    make_optimizer(name)->minimize(ev, warm_start(fn), rng);
    best.push_back(ev.best_f());
  }
  std::nth_element(best.begin(), best.begin() + 7, best.end());
  return best[7];
}

// A sanity check, not a target: each pagmo algorithm at its defaults does better than
// uniform sampling at the same budget (sphere-5, 2000 evaluations, 15 seeds).
TEST(PagmoRoster, EachBeatsRandomSearchOnTheSphere) {
  const double random = median_best("random");
  for (const auto& name : pagmo_names()) {
    EXPECT_LT(median_best(name), random) << name << " (random search: " << random << ")";
  }
}

}  // namespace
}  // namespace swarmbench
