#pragma once
// The tabu operator, one for every searching algorithm (protocol §4).
//
// Before a new candidate is evaluated, the algorithm hands it to admit(). With the
// screen on, admit() asks the objective's tabu screen through the Evaluator, which
// charges each call screen_cost of an evaluation against the same budget as F (so the
// screen is metered like any other question asked of the objective). The coordinates
// the screen blames (for the step problem: the robots whose move is tabu) are redrawn
// uniformly in the box, up to `redraws` times. A candidate still tabu after that is
// evaluated anyway (keep = true), or dropped unevaluated (keep = false); drops are
// limited to one per evaluation of the budget, after which still-tabu candidates are
// evaluated, so a search always makes progress and always ends. `scope` chooses whether
// soft constraints (the step problem's revisits) are screened or left to F.
// The screen is off by default; the "-tabu" registrations turn it on.
// Not thread-safe: one per minimize() call.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "algorithms/params.hpp"
#include "algorithms/registry.hpp"
#include "core/evaluator.hpp"
#include "core/random.hpp"

namespace swarmbench {

struct TabuSettings {
  bool enabled = false;
  int redraws = 10;
  ScreenScope scope = ScreenScope::hard;
  bool keep = true;
};

// The operator's parameters, which every searcher's declaration includes (over its
// `tabu` member): tabu (0/1), tabu_redraws, tabu_revisits, tabu_keep.
const ParamDeclaration<TabuSettings>& tabu_params();
// A searcher's registration with the screen's default set: with `tabu`, named
// "<name>-tabu", the screen on by default, and the description saying so; without, off.
AlgorithmInfo with_tabu_screen(AlgorithmInfo info, bool tabu);

class TabuScreen {
 public:
  TabuScreen(const TabuSettings& settings, Evaluator& evaluator, Rng& rng);

  // Screens x in place (redrawing blamed coordinates); false: drop it, do not evaluate.
  bool admit(Eigen::Ref<Eigen::VectorXd> x);
  // Whether screening one more candidate can still pay off when `pending` admitted
  // candidates already wait for an evaluation: with the screen on, a screen call is
  // wasted unless the budget left covers the pending evaluations and this one. Always
  // true with the screen off, so an unscreened search draws the same candidates as a
  // search that has no screen at all.
  bool affordable(std::size_t pending) const;
  // Screens the columns of X while affordable(); moves the admitted ones to the front
  // (in order) and returns their count; `kept` receives their original column indices.
  Eigen::Index admit_columns(Eigen::Ref<Eigen::MatrixXd> X, std::vector<Eigen::Index>& kept);

  bool enabled() const { return settings_.enabled; }
  std::size_t dropped() const { return dropped_; }

 private:
  TabuSettings settings_;
  Evaluator& ev_;
  Rng& rng_;
  std::vector<std::uint8_t> culprits_;
  std::vector<std::uint8_t> redrawn_;  // the coordinates the last redraw changed
  std::size_t dropped_ = 0;
};

// A searcher's first population: the columns of X are the warm start's (as given, at
// most X.cols()), then uniform samples through the screen while affordable(). The warm
// start is evaluated first, so an expensive screen never leaves a search with nothing
// evaluated. Returns how many leading columns were evaluated (f holds their values).
Eigen::Index initial_population(Evaluator& ev, TabuScreen& screen, Rng& rng, const Eigen::MatrixXd& warm_start,
                                Eigen::MatrixXd& X, Eigen::VectorXd& f);

}  // namespace swarmbench
