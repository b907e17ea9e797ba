#include "algorithms/hbmo.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include <fmt/format.h>

#include "algorithms/sampling.hpp"
#include "core/error.hpp"

namespace swarmbench {
namespace hbmo {

double mating_probability(double drone_fitness, double queen_fitness, double speed) {
  return std::exp(-std::abs(drone_fitness - queen_fitness) / speed);
}

bool Spermatheca::store(const Eigen::VectorXd& x) {
  if (full()) return false;
  sperm_.push_back(x);
  return true;
}

bool offer_to_queen(Member& queen, const Member& brood) {
  if (!(brood.f < queen.f)) return false;
  queen = brood;
  return true;
}

}  // namespace hbmo

namespace {

using hbmo::Member;

bool by_fitness(const Member& a, const Member& b) { return a.f < b.f; }

// One run of the colony over one Evaluator.
class Colony {
 public:
  Colony(const hbmo::Settings& s, Evaluator& ev, Rng& rng)
      : s_(s), ev_(ev), rng_(rng), screen_(s.tabu, ev, rng), width_(ev.upper() - ev.lower()) {}

  // Evaluates the columns of X that fit the budget and appends them to `out`.
  void evaluate_into(const Eigen::Ref<const Eigen::MatrixXd>& X, std::vector<Member>& out) {
    if (f_.size() < X.cols()) f_.resize(X.cols());
    const std::size_t n = ev_.evaluate_into(X, f_);
    for (std::size_t j = 0; j < n; ++j) out.push_back({X.col(static_cast<Eigen::Index>(j)), f_(static_cast<Eigen::Index>(j))});
  }

  // Makes a candidate and passes it through the tabu operator; false: dropped.
  template <typename Make>
  bool draw(Eigen::VectorXd& x, Make make) {
    make(x);
    return screen_.admit(x);
  }

  void add_random_drones(int count, std::vector<Member>& out) {
    if (batch_.cols() < count) batch_.resize(ev_.dimension(), count);
    Eigen::Index k = 0;
    for (int i = 0; i < count && screen_.affordable(static_cast<std::size_t>(k)); ++i) {
      if (draw(x_, [&](Eigen::VectorXd& y) { uniform_in_box(rng_, ev_.lower(), ev_.upper(), y); })) batch_.col(k++) = x_;
    }
    evaluate_into(batch_.leftCols(k), out);
  }

  // Eq. (5) and (6): the queen's flight fills the spermatheca.
  hbmo::Spermatheca fly(const std::vector<Member>& drones, const Member& queen) {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (const Member& d : drones) {
      lo = std::min(lo, d.f);
      hi = std::max(hi, d.f);
    }
    const double spread = std::isfinite(hi - lo) && hi > lo ? hi - lo : 1.0;
    hbmo::Flight flight{rng_.uniform(s_.speed_min, s_.speed_max) * spread,
                        rng_.uniform(s_.energy_min, s_.energy_max)};
    hbmo::Spermatheca sperm(static_cast<std::size_t>(s_.spermatheca));
    std::vector<int>& order = order_;
    order.resize(drones.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    shuffle(order, rng_);
    for (std::size_t k = 0; flight.energy >= s_.energy_threshold && !sperm.full() && !order.empty(); ++k) {
      const Member& drone = drones[static_cast<std::size_t>(order[k % order.size()])];
      if (rng_.uniform() < hbmo::mating_probability(drone.f, queen.f, flight.speed)) sperm.store(drone.x);
      flight.transition(s_.alpha, s_.gamma);
    }
    if (sperm.sperm().empty() && !drones.empty()) {
      // A flight that met no acceptable drone still mates with the closest in fitness.
      sperm.store(std::min_element(drones.begin(), drones.end(), [&](const Member& a, const Member& b) {
                    return std::abs(a.f - queen.f) < std::abs(b.f - queen.f);
                  })->x);
    }
    return sperm;
  }

  // Blend crossover with the queen, then mutation scaled by the sperm-queen distance.
  void breed(const Eigen::VectorXd& queen, const Eigen::VectorXd& sperm, Eigen::VectorXd& brood) {
    for (Eigen::Index i = 0; i < brood.size(); ++i) {
      const double gap = sperm(i) - queen(i);
      brood(i) = queen(i) + rng_.uniform() * gap;
      if (rng_.uniform() < s_.mutation_rate) {
        const double scale = std::max(std::abs(gap), 1e-9 * width_(i));
        brood(i) += s_.mutation_scale * scale * rng_.normal();
      }
    }
    reflect_into_box(brood, ev_.lower(), ev_.upper());
  }

  // Workers: a Gaussian local search whose step grows on success and shrinks on failure.
  void care(Member& brood, std::size_t evaluations) {
    Eigen::VectorXd& y = x_;
    for (std::size_t k = 0; k < evaluations && ev_.remaining() > 0; ++k) {
      const bool ok = draw(y, [&](Eigen::VectorXd& z) {
        for (Eigen::Index i = 0; i < z.size(); ++i) z(i) = brood.x(i) + worker_step_ * width_(i) * rng_.normal();
        reflect_into_box(z, ev_.lower(), ev_.upper());
      });
      if (!ok) continue;
      double fy = 0.0;
      if (!ev_.evaluate(y, fy)) return;
      if (fy < brood.f) {
        brood.x = y;
        brood.f = fy;
        worker_step_ = std::min(1.0, worker_step_ * 1.5);
      } else {
        worker_step_ = std::max(1e-12, worker_step_ * 0.9);
      }
    }
  }

  void run(const Eigen::MatrixXd& warm_start, Member& queen) {
    const Eigen::Index d = ev_.dimension();
    worker_step_ = s_.worker_step;
    std::vector<Member> drones;
    evaluate_into(warm_start, drones);
    add_random_drones(s_.drones - static_cast<int>(drones.size()), drones);
    if (drones.empty()) return;
    // The queen is the best of the first drones; she leaves them, so she never mates with herself.
    const auto best = std::min_element(drones.begin(), drones.end(), by_fitness);
    queen = *best;
    drones.erase(best);
    // Flights until the budget is spent: no rule ends the search early.
    while (ev_.remaining() > 0) {
      if (drones.empty()) add_random_drones(s_.drones, drones);
      const hbmo::Spermatheca sperm = fly(drones, queen);
      const auto sperm_count = static_cast<Eigen::Index>(sperm.sperm().size());
      if (batch_.cols() < sperm_count) batch_.resize(d, sperm_count);
      Eigen::Index k = 0;
      for (const Eigen::VectorXd& s : sperm.sperm()) {
        if (!screen_.affordable(static_cast<std::size_t>(k))) break;
        if (draw(x_, [&](Eigen::VectorXd& b) { breed(queen.x, s, b); })) batch_.col(k++) = x_;
      }
      std::vector<Member> broods;
      evaluate_into(batch_.leftCols(k), broods);
      std::vector<Member> fresh;
      add_random_drones(s_.random_drones, fresh);
      std::sort(broods.begin(), broods.end(), by_fitness);
      if (!broods.empty() && s_.worker_share > 0.0) {
        // Workers spend worker_share of the flight's evaluations (broods, fresh drones, theirs).
        const double share = s_.worker_share / (1.0 - s_.worker_share);
        const auto others = static_cast<double>(broods.size() + fresh.size());
        care(broods.front(), std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(share * others))));
      }
      std::vector<Member> next;
      const Member old_queen = queen;
      if (!broods.empty() && hbmo::offer_to_queen(queen, broods.front())) {
        next.push_back(old_queen);
        next.insert(next.end(), std::make_move_iterator(broods.begin() + 1), std::make_move_iterator(broods.end()));
      } else {
        next = std::move(broods);
      }
      next.insert(next.end(), std::make_move_iterator(fresh.begin()), std::make_move_iterator(fresh.end()));
      std::sort(drones.begin(), drones.end(), by_fitness);
      for (std::size_t i = 0; i < drones.size() && next.size() < static_cast<std::size_t>(s_.drones); ++i) {
        next.push_back(std::move(drones[i]));
      }
      drones = std::move(next);
    }
  }

 private:
  const hbmo::Settings& s_;
  Evaluator& ev_;
  Rng& rng_;
  TabuScreen screen_;
  Eigen::VectorXd width_;
  double worker_step_ = 0.0;
  // Reused across flights, so that a flight allocates little.
  Eigen::VectorXd x_ = Eigen::VectorXd(width_.size());
  Eigen::MatrixXd batch_;
  Eigen::VectorXd f_;
  std::vector<int> order_;
};

}  // namespace

namespace {

void require_order(const std::string& algorithm, const char* low, double lo, const char* high, double hi) {
  if (hi < lo) {
    throw Error(out_of_range(fmt::format("{}.{}", algorithm, high), fmt::format("{}", hi), fmt::format("[{} = {}, ...]", low, lo)));
  }
}

}  // namespace

HbmoOptimizer::HbmoOptimizer(hbmo::Settings settings) : settings_(std::move(settings)) {
  const hbmo::Settings& s = settings_;
  require_order(s.name, "speed_min", s.speed_min, "speed_max", s.speed_max);
  require_order(s.name, "energy_min", s.energy_min, "energy_max", s.energy_max);
  if (s.energy_threshold >= s.energy_min) {
    throw Error(out_of_range(s.name + ".energy_threshold", fmt::format("{}", s.energy_threshold),
                             fmt::format("(0, energy_min = {})", s.energy_min)));
  }
  if (s.random_drones > s.drones) {
    throw Error(out_of_range(s.name + ".random_drones", fmt::format("{}", s.random_drones),
                             fmt::format("[0, drones = {}]", s.drones)));
  }
}

void HbmoOptimizer::check_budget(std::size_t budget) const {
  // One flight needs the initial drones and at least one brood per sperm.
  const auto need = static_cast<std::size_t>(settings_.drones + settings_.spermatheca);
  if (need > budget) {
    const long most = static_cast<long>(budget) - settings_.drones;
    throw Error(BadValue{name() + ".spermatheca", fmt::format("{}", settings_.spermatheca),
                         fmt::format("[1, {}]", std::max(0L, most)),
                         fmt::format("{{value}} is out of range for a budget of {} evaluations with {} drones; allowed "
                                     "{{allowed}} (or fewer drones)",
                                     budget, settings_.drones)});
  }
}

void HbmoOptimizer::minimize(Evaluator& evaluator, const Eigen::MatrixXd& warm_start, Rng& rng) {
  queen_ = {};
  Colony colony(settings_, evaluator, rng);
  colony.run(warm_start, queen_);
}

const ParamDeclaration<hbmo::Settings>& hbmo_params() {
  using S = hbmo::Settings;
  static const auto d =
      ParamDeclaration<S>()
          .real("alpha", &S::alpha, Range::open(0, 1), "queen's speed decay per transition, eq. (6)")
          .real("gamma", &S::gamma, Range::open(0, 1), "queen's energy decay per transition, eq. (6)")
          .real("speed_min", &S::speed_min, Range::open_closed(0, 100),
                "S(0) lower end, as a fraction of the drones' fitness spread")
          .real("speed_max", &S::speed_max, Range::open_closed(0, 100), "S(0) upper end (>= speed_min)")
          .real("energy_min", &S::energy_min, Range::open_closed(0, 1), "E(0) lower end")
          .real("energy_max", &S::energy_max, Range::open_closed(0, 1), "E(0) upper end (>= energy_min)")
          .real("energy_threshold", &S::energy_threshold, Range::open(0, 1),
                "a flight ends when energy falls below this (< energy_min)")
          .integer("drones", &S::drones, Range::closed(2, 10000), "drones the queen can meet per flight")
          .integer("spermatheca", &S::spermatheca, Range::closed(1, 10000), "spermatheca capacity M: broods per flight")
          .integer("random_drones", &S::random_drones, Range::closed(0, 10000),
                   "fresh random drones per flight (<= drones)")
          .real("mutation_rate", &S::mutation_rate, Range::closed(0, 1), "probability that a brood coordinate mutates")
          .real("mutation_scale", &S::mutation_scale, Range::closed(0, 10),
                "mutation sd as a multiple of the sperm-queen gap")
          .real("worker_share", &S::worker_share, Range::closed(0, 0.9),
                "share of each flight's evaluations spent by workers on the best brood")
          .real("worker_step", &S::worker_step, Range::open_closed(0, 1),
                "workers' initial step, as a fraction of the box width")
          .include(&S::tabu, tabu_params());
  return d;
}

ParamValues HbmoOptimizer::parameters() const { return hbmo_params().read(settings_); }

AlgorithmInfo hbmo_info(bool tabu) {
  AlgorithmInfo info = with_tabu_screen(searcher<HbmoOptimizer>("hbmo", "", hbmo_params()), tabu);
  info.description = tabu ? "Honey Bee Mating Optimization with the paper's tabu lists (the hybrid)"
                          : "Honey Bee Mating Optimization without the tabu screen (ablation)";
  return info;
}

}  // namespace swarmbench
