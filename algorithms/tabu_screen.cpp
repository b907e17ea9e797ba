#include "algorithms/tabu_screen.hpp"

#include "algorithms/sampling.hpp"

namespace swarmbench {

const ParamDeclaration<TabuSettings>& tabu_params() {
  static const auto d =
      ParamDeclaration<TabuSettings>()
          .flag("tabu", &TabuSettings::enabled,
                "1: screen every new candidate with the tabu lists before it is evaluated (charged screen_cost)")
          .integer("tabu_redraws", &TabuSettings::redraws, Range::closed(0, 1000),
                   "redraws of the coordinates the screen blames before the candidate is kept or dropped")
          .integer("tabu_revisits", &TabuSettings::scope, Range::closed(0, 1),
                   "1: revisits (soft) are tabu too; 0: the screen consults the hard constraints, F scores revisits")
          .flag("tabu_keep", &TabuSettings::keep,
                "1: a candidate still tabu after the redraws is evaluated; 0: it is dropped unevaluated");
  return d;
}

AlgorithmInfo with_tabu_screen(AlgorithmInfo info, bool tabu) {
  for (ParamSpec& p : info.params) {
    if (p.name == "tabu") p.default_value = tabu ? 1.0 : 0.0;
  }
  if (tabu) {
    info.name += "-tabu";
    info.description += ", with the tabu screen";
  }
  return info;
}

TabuScreen::TabuScreen(const TabuSettings& settings, Evaluator& evaluator, Rng& rng)
    : settings_(settings), ev_(evaluator), rng_(rng) {}

bool TabuScreen::admit(Eigen::Ref<Eigen::VectorXd> x) {
  if (!settings_.enabled || !ev_.has_screen()) return true;
  // A screen call the budget cannot afford leaves no evaluation either (screen_cost <= 1):
  // the candidate passes and the Evaluator cuts it.
  // After a redraw only the redrawn coordinates are screened again: the others were clear
  // and have not changed (Objective::is_tabu_after_redraw).
  const std::vector<std::uint8_t>* recheck = nullptr;
  for (int attempt = 0; attempt < settings_.redraws; ++attempt) {
    if (!ev_.can_screen() || !ev_.is_tabu(x, &culprits_, settings_.scope, recheck)) return true;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      if (culprits_[static_cast<std::size_t>(i)] != 0) x(i) = rng_.uniform(ev_.lower()(i), ev_.upper()(i));
    }
    redrawn_.swap(culprits_);
    recheck = &redrawn_;
  }
  if (!ev_.can_screen() || !ev_.is_tabu(x, nullptr, settings_.scope, recheck)) return true;
  if (settings_.keep || dropped_ >= ev_.budget()) return true;
  ++dropped_;
  return false;
}

bool TabuScreen::affordable(std::size_t pending) const {
  return !settings_.enabled || !ev_.has_screen() || ev_.remaining() > pending;
}

Eigen::Index TabuScreen::admit_columns(Eigen::Ref<Eigen::MatrixXd> X, std::vector<Eigen::Index>& kept) {
  kept.clear();
  for (Eigen::Index j = 0; j < X.cols() && affordable(kept.size()); ++j) {
    if (!admit(X.col(j))) continue;
    const auto k = static_cast<Eigen::Index>(kept.size());
    if (k != j) X.col(k) = X.col(j);
    kept.push_back(j);
  }
  return static_cast<Eigen::Index>(kept.size());
}

Eigen::Index initial_population(Evaluator& ev, TabuScreen& screen, Rng& rng, const Eigen::MatrixXd& warm_start,
                                Eigen::MatrixXd& X, Eigen::VectorXd& f) {
  const Eigen::Index k = X.cols();
  const Eigen::Index warm = std::min<Eigen::Index>(warm_start.cols(), k);
  X.leftCols(warm) = warm_start.leftCols(warm);
  Eigen::VectorXd warm_f;
  const auto warm_done = static_cast<Eigen::Index>(ev.evaluate(X.leftCols(warm), warm_f));
  Eigen::Index drawn = warm;
  for (; drawn < k && screen.affordable(static_cast<std::size_t>(drawn - warm)); ++drawn) {
    do {
      uniform_in_box(rng, ev.lower(), ev.upper(), X.col(drawn));
    } while (!screen.admit(X.col(drawn)));
  }
  Eigen::VectorXd rest_f;
  const auto rest_done = warm_done < warm ? Eigen::Index{0}
                                          : static_cast<Eigen::Index>(ev.evaluate(X.middleCols(warm, drawn - warm), rest_f));
  f.resize(warm_done + rest_done);
  f.head(warm_done) = warm_f;
  f.tail(rest_done) = rest_f;
  return warm_done + rest_done;
}

}  // namespace swarmbench
