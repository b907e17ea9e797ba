// The shared tabu operator: what it redraws, when it drops, what it costs, and that
// every "-tabu" searcher goes through it.
#include "algorithms/tabu_screen.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "algorithms/registry.hpp"
#include "scenarios/standard_functions.hpp"

namespace swarmbench {
namespace {

// On [-1, 1]^d: x0 > 0 is tabu (coordinate 0 blamed), or everything is (all blamed).
// `screen` = false: is_tabu still forbids, but has_tabu_screen() says there is none.
// Records every candidate it evaluates.
class Tabu final : public Objective {
 public:
  enum class Kind { half, all };
  explicit Tabu(int d, Kind kind = Kind::half, bool screen = true) : d_(d), kind_(kind), screen_(screen) {}
  int dimension() const override { return d_; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Constant(d_, -1); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Constant(d_, 1); }
  void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> f) const override {
    for (Eigen::Index j = 0; j < X.cols(); ++j) {
      const Eigen::VectorXd target = Eigen::VectorXd::LinSpaced(d_, 0.5, -0.1);  // x0 = 0.5: in the tabu half
      f(j) = (X.col(j) - target).squaredNorm();
      seen.push_back(X.col(j));
    }
  }
  bool has_tabu_screen() const override { return screen_; }
  bool is_tabu(const Eigen::Ref<const Eigen::VectorXd>& x, std::vector<std::uint8_t>* culprits,
               ScreenScope /*scope*/) const override {
    const bool tabu = kind_ == Kind::all || x(0) > 0;
    if (culprits != nullptr) {
      culprits->assign(static_cast<std::size_t>(d_), kind_ == Kind::all ? 1 : 0);
      (*culprits)[0] = tabu ? 1 : 0;
    }
    return tabu;
  }
  mutable std::vector<Eigen::VectorXd> seen;

 private:
  int d_;
  Kind kind_;
  bool screen_;
};

TabuSettings on(int redraws, bool keep) { return {true, redraws, ScreenScope::hard, keep}; }

TEST(TabuScreen, RedrawsOnlyTheBlamedCoordinates) {
  const Tabu fn(4);
  int admitted = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    Evaluator ev(fn, 100, 0.0);
    Rng rng(seed);
    TabuScreen screen(on(3, false), ev, rng);
    Eigen::VectorXd x(4);
    x << 0.7, 0.1, -0.3, 0.9;
    const bool ok = screen.admit(x);
    EXPECT_EQ(x.tail(3), Eigen::Vector3d(0.1, -0.3, 0.9)) << seed;
    EXPECT_TRUE(x(0) >= -1.0 && x(0) <= 1.0) << seed;
    if (ok) {
      ++admitted;
      EXPECT_LE(x(0), 0.0) << seed;
    }
    EXPECT_LE(ev.screened(), 4U);  // the first screen and 3 redraws
    EXPECT_EQ(ev.used(), 0U);      // admitting evaluates nothing
  }
  EXPECT_GT(admitted, 150);  // P(still tabu after 3 redraws) = 1/8
  EXPECT_LT(admitted, 200);  // and sometimes it is dropped
}

TEST(TabuScreen, AFreeCandidateIsLeftAloneForOneScreenCall) {
  const Tabu fn(3);
  Evaluator ev(fn, 10, 0.5);
  Rng rng(1);
  TabuScreen screen(on(10, false), ev, rng);
  Eigen::VectorXd x = Eigen::Vector3d(-0.2, 0.4, 0.9);
  EXPECT_TRUE(screen.admit(x));
  EXPECT_EQ(x, Eigen::Vector3d(-0.2, 0.4, 0.9));
  EXPECT_EQ(ev.screened(), 1U);
  EXPECT_EQ(screen.dropped(), 0U);
}

TEST(TabuScreen, KeepDecidesTheFateOfAStillTabuCandidate) {
  const Tabu fn(2, Tabu::Kind::all);
  for (const bool keep : {false, true}) {
    Evaluator ev(fn, 50, 0.0);
    Rng rng(2);
    TabuScreen screen(on(5, keep), ev, rng);
    Eigen::VectorXd x = Eigen::Vector2d(0.3, 0.3);
    EXPECT_EQ(screen.admit(x), keep);
    EXPECT_EQ(ev.screened(), 6U);  // 5 redraws, then the final verdict
    EXPECT_EQ(screen.dropped(), keep ? 0U : 1U);
    EXPECT_NE(x, Eigen::Vector2d(0.3, 0.3));  // both coordinates blamed, redrawn
  }
}

TEST(TabuScreen, DropsNeverExceedTheBudget) {
  const Tabu fn(2, Tabu::Kind::all);
  Evaluator ev(fn, 7, 0.0);
  Rng rng(3);
  TabuScreen screen(on(2, false), ev, rng);
  Eigen::VectorXd x = Eigen::Vector2d::Zero();
  int calls = 0;
  while (!screen.admit(x)) ASSERT_LT(++calls, 100);
  EXPECT_EQ(calls, 7);
  EXPECT_EQ(screen.dropped(), 7U);
  EXPECT_TRUE(screen.admit(x));  // and from then on everything passes
  EXPECT_EQ(screen.dropped(), 7U);
}

TEST(TabuScreen, AScreenTheBudgetCannotAffordLetsTheCandidatePass) {
  const Tabu fn(2, Tabu::Kind::all);
  Evaluator ev(fn, 5, 1.0);
  Rng rng(4);
  TabuScreen screen(on(10, false), ev, rng);
  Eigen::VectorXd x = Eigen::Vector2d::Zero();
  EXPECT_TRUE(screen.admit(x));  // 5 screens, then no budget left to ask
  EXPECT_EQ(ev.screened(), 5U);
  EXPECT_EQ(ev.remaining(), 0U);
  EXPECT_LE(ev.charged(), 5.0);
}

TEST(TabuScreen, AdmitColumnsMovesTheAdmittedToTheFront) {
  const Tabu fn(2);
  Evaluator ev(fn, 10, 0.0);
  Rng rng(5);
  TabuScreen screen(on(0, false), ev, rng);  // no redraws: a tabu column is dropped
  Eigen::MatrixXd X(2, 4);
  X << 0.5, -0.2, 0.3, -0.9, 1, 2, 3, 4;
  std::vector<Eigen::Index> kept;
  EXPECT_EQ(screen.admit_columns(X, kept), 2);
  EXPECT_EQ(kept, (std::vector<Eigen::Index>{1, 3}));
  EXPECT_EQ(X.col(0), Eigen::Vector2d(-0.2, 2));
  EXPECT_EQ(X.col(1), Eigen::Vector2d(-0.9, 4));
  EXPECT_EQ(screen.dropped(), 2U);
}

TEST(TabuScreen, NoScreenCallWhenOffOrWithoutAScreen) {
  const Tabu with(2, Tabu::Kind::all);
  const Tabu without(2, Tabu::Kind::all, /*screen=*/false);
  for (const auto& [fn, settings] : {std::pair{&with, TabuSettings{}}, std::pair{&without, on(10, false)}}) {
    Evaluator ev(*fn, 10, 0.0);
    Rng rng(6);
    TabuScreen screen(settings, ev, rng);
    Eigen::VectorXd x = Eigen::Vector2d(0.5, 0.5);
    EXPECT_TRUE(screen.admit(x));
    EXPECT_EQ(x, Eigen::Vector2d(0.5, 0.5));
    EXPECT_EQ(ev.screened(), 0U);
  }
}

std::vector<std::string> tabu_names() {
  std::vector<std::string> names;
  for (const auto& a : algorithms()) {
    if (a.name.ends_with("-tabu")) names.push_back(a.name);
  }
  return names;
}

TEST(TabuScreen, TheSearchersMakeNoScreenCallWhenOffOrWithoutAScreen) {
  ASSERT_EQ(tabu_names().size(), 5U);
  for (const auto& name : tabu_names()) {
    const FencedFunction fenced(StandardFunction(StandardFunction::Kind::rastrigin, 3));
    Evaluator off(fenced, 200, 0.5);
    Rng rng(7);
    make_optimizer(name, {{"tabu", 0}})->minimize(off, Eigen::MatrixXd::Constant(3, 1, 2.5), rng);
    EXPECT_EQ(off.screened(), 0U) << name;
    EXPECT_EQ(off.used(), 200U) << name;
    const StandardFunction plain(StandardFunction::Kind::rastrigin, 3);
    Evaluator none(plain, 200, 0.5);
    make_optimizer(name)->minimize(none, Eigen::MatrixXd::Constant(3, 1, 2.5), rng);
    EXPECT_EQ(none.screened(), 0U) << name;
    EXPECT_EQ(none.used(), 200U) << name;
  }
}

TEST(TabuScreen, TabuCandidatesAreNeverEvaluated) {
  const Eigen::MatrixXd warm = Eigen::MatrixXd::Constant(3, 1, -0.5);  // outside the tabu half
  for (const auto& name : tabu_names()) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const Tabu fn(3);
      Evaluator ev(fn, 500, 0.0);
      Rng rng(seed);
      make_optimizer(name, {{"tabu_keep", 0}})->minimize(ev, warm, rng);
      EXPECT_EQ(ev.used(), 500U) << name << " seed " << seed;
      EXPECT_EQ(fn.seen.size(), ev.used());
      EXPECT_GE(ev.screened(), fn.seen.size() - 1) << name;  // every new candidate, at least once
      for (const auto& x : fn.seen) ASSERT_LE(x(0), 0.0) << name << " seed " << seed;
    }
    // Without the screen the same search does evaluate the tabu half: the check can fail.
    const std::string plain = name.substr(0, name.size() - 5);
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const Tabu fn(3);
      Evaluator ev(fn, 500, 0.0);
      Rng rng(seed);
      make_optimizer(plain)->minimize(ev, warm, rng);
      EXPECT_TRUE(std::any_of(fn.seen.begin(), fn.seen.end(), [](const auto& x) { return x(0) > 0; }))
          << plain << " seed " << seed;
      EXPECT_EQ(ev.screened(), 0U) << plain;
    }
  }
}

TEST(TabuScreen, SettingsComeFromTheNamedParameters) {
  const auto& declared = tabu_params();
  const TabuSettings d = declared.build(Params("x", declared.specs(TabuSettings{true}), {}));
  EXPECT_TRUE(d.enabled);
  EXPECT_EQ(d.redraws, 10);
  EXPECT_EQ(d.scope, ScreenScope::hard);
  EXPECT_TRUE(d.keep);
  const TabuSettings s = declared.build(
      Params("x", declared.specs(), {{"tabu_redraws", 3}, {"tabu_revisits", 1}, {"tabu_keep", 0}}));
  EXPECT_FALSE(s.enabled);
  EXPECT_EQ(s.redraws, 3);
  EXPECT_EQ(s.scope, ScreenScope::hard_and_soft);
  EXPECT_FALSE(s.keep);
  EXPECT_EQ(declared.read(s), (ParamValues{{"tabu", 0}, {"tabu_redraws", 3}, {"tabu_revisits", 1}, {"tabu_keep", 0}}));
}

}  // namespace
}  // namespace swarmbench
