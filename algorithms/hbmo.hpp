#pragma once
// Honey Bee Mating Optimization, with and without the paper's tabu lists (protocol §4).
//
// The queen is the best solution; she is not among the drones she meets. Each mating flight starts with speed S(0) and energy
// E(0) drawn in [min, max]; the speed's scale is the spread of fitness among the drones,
// so acceptance does not depend on the units of F. The queen meets drones in random
// order (cycling if needed); each is stored in the spermatheca with probability
// exp(-|f(D) - f(Q)| / S) (eq. 5); after each transition S <- alpha S, E <- gamma E
// (eq. 6). The flight ends when E falls below the threshold or the spermatheca is full.
// One brood per stored sperm: a blend crossover with the queen, then Gaussian mutation
// scaled by the sperm-queen distance. Workers (a self-adapting Gaussian local search)
// improve the best brood with `worker_share` of each flight's evaluations. A better
// brood replaces the queen (the old queen becomes a drone); the other broods, a few
// fresh random drones and the best old drones form the next flight's drones. Flights
// go on until the budget is spent.
//
// hbmo-tabu passes every new candidate (drones, broods, workers' steps) through the
// shared tabu operator (algorithms/tabu_screen.hpp); hbmo is the same search with the
// screen off. The warm start is evaluated as given, like every algorithm's.
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/params.hpp"
#include "algorithms/registry.hpp"
#include "algorithms/tabu_screen.hpp"
#include "core/optimizer.hpp"

namespace swarmbench {

namespace hbmo {

// Eq. (5): the probability that the queen stores the sperm of a drone.
double mating_probability(double drone_fitness, double queen_fitness, double speed);

// The queen's speed and energy during one flight, decayed by eq. (6).
struct Flight {
  double speed = 0.0;
  double energy = 0.0;
  void transition(double alpha, double gamma) {
    speed *= alpha;
    energy *= gamma;
  }
};

struct Member {
  Eigen::VectorXd x;
  double f = 0.0;
};

// The queen's store of sperm; never holds more than its capacity.
class Spermatheca {
 public:
  explicit Spermatheca(std::size_t capacity) : capacity_(capacity) {}
  bool full() const { return sperm_.size() >= capacity_; }
  // Stores a copy unless full; returns whether it did.
  bool store(const Eigen::VectorXd& x);
  const std::vector<Eigen::VectorXd>& sperm() const { return sperm_; }
  std::size_t capacity() const { return capacity_; }

 private:
  std::size_t capacity_;
  std::vector<Eigen::VectorXd> sperm_;
};

// A strictly better brood always replaces the queen; returns whether it did.
bool offer_to_queen(Member& queen, const Member& brood);

struct Settings {
  std::string name = "hbmo-tabu";
  TabuSettings tabu{true};
  double alpha = 0.9;
  double gamma = 0.9;
  double speed_min = 0.5;
  double speed_max = 1.0;
  double energy_min = 0.5;
  double energy_max = 1.0;
  double energy_threshold = 0.05;
  int drones = 20;
  int spermatheca = 10;
  int random_drones = 4;
  double mutation_rate = 0.2;
  double mutation_scale = 0.5;
  double worker_share = 0.25;
  double worker_step = 0.05;
};

}  // namespace hbmo

class HbmoOptimizer final : public Optimizer {
 public:
  // Throws Error when related parameters disagree (speed_max < speed_min, ...).
  explicit HbmoOptimizer(hbmo::Settings settings);
  std::string name() const override { return settings_.name; }
  void minimize(Evaluator& evaluator, const Eigen::MatrixXd& warm_start, Rng& rng) override;
  void check_budget(std::size_t budget) const override;
  ParamValues parameters() const override;

  // After minimize(): the final queen.
  const hbmo::Member& queen() const { return queen_; }

 private:
  hbmo::Settings settings_;
  hbmo::Member queen_;
};

const ParamDeclaration<hbmo::Settings>& hbmo_params();
AlgorithmInfo hbmo_info(bool tabu);

}  // namespace swarmbench
