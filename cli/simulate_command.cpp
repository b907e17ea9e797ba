#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "algorithms/registry.hpp"
#include "analysis/episode_svg.hpp"
#include "analysis/trajectory_csv.hpp"
#include "cli/commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "experiments/simulate.hpp"
#include "scenarios/paper_problems.hpp"

namespace swarmbench::cli {
namespace {

struct SimulateFlags {
  int problem = 1;
  int run = 1;
  std::string seed = "1";
  std::string algorithm = "greedy";
  std::vector<std::string> params;
  std::string mode = "centralized";
  std::optional<int> robots;
  std::optional<int> obstacles;
  std::optional<double> speed;
  std::optional<int> horizon;
  std::optional<int> budget_per_robot;
  std::optional<double> screen_cost;
  std::string scenario;
  std::string save_scenario;
  std::string trajectory;
  std::string svg;
};

// The master seed as a spec can write it: an integer in [0, 2^63 - 1], digits only.
std::uint64_t parse_seed(const std::string& text) {
  constexpr std::uint64_t max = std::numeric_limits<std::int64_t>::max();
  std::uint64_t seed = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text.front())) || ec != std::errc() ||
      end != text.data() + text.size() || seed > max) {
    throw Error(fmt::format("--seed: '{}' is out of range; allowed an integer in [0, {}]", text, max));
  }
  return seed;
}

SimulateRequest make_request(const SimulateFlags& f) {
  SimulateRequest rq;
  rq.problem = static_cast<int>(require_in_range("--problem", f.problem, 1, paper_problem_count));
  rq.run = static_cast<int>(require_in_range("--run", f.run, 1, 1'000'000));
  rq.master_seed = parse_seed(f.seed);
  rq.algorithm = f.algorithm;
  for (const std::string& text : f.params) {
    const auto [name, value] = split_param_assignment(text);
    if (!rq.algorithm_params.emplace(name, param_value(rq.algorithm, name, value)).second) {
      throw Error(fmt::format("--param: {} is given twice", name));
    }
  }
  rq.episode.mode = f.mode == "decentralized" ? PlanningMode::decentralized : PlanningMode::centralized;
  if (f.budget_per_robot) rq.episode.problem.budget_per_robot = *f.budget_per_robot;
  if (f.screen_cost) rq.episode.problem.screen_cost = require_in_range("--screen-cost", *f.screen_cost, 0.0, 1.0);
  request_planning(rq);  // fail on a bad algorithm or parameter before any work
  if (!f.scenario.empty()) {
    for (const auto& [set, flag] : {std::pair{f.robots.has_value(), "--robots"},
                                    {f.obstacles.has_value(), "--obstacles"},
                                    {f.speed.has_value(), "--speed"},
                                    {f.horizon.has_value(), "--horizon"}}) {
      if (set) throw Error(fmt::format("{}: cannot be combined with --scenario, which fixes the world", flag));
    }
    rq.scenario_file = f.scenario;
    return rq;
  }
  rq.scenario = paper_problem(rq.problem);
  if (f.robots) rq.scenario.robots = *f.robots;
  if (f.obstacles) rq.scenario.obstacles = *f.obstacles;
  if (f.speed) rq.scenario.world.robot_speed = *f.speed;
  if (f.horizon) rq.scenario.world.horizon = *f.horizon;
  rq.scenario.validate();
  return rq;
}

void print_metrics(const SimulateRequest& rq, const SimulateResult& r) {
  const EpisodeMetrics& m = r.metrics;
  const WorldConfig& c = r.initial.config();
  fmt::print("swarmbench simulate: problem {}, run {}, algorithm {} ({})\n", rq.problem, rq.run,
             rq.algorithm, rq.episode.mode == PlanningMode::centralized ? "centralized" : "decentralized");
  if (!rq.algorithm_params.empty()) {
    std::string given;
    const AlgorithmInfo& info = find_algorithm(rq.algorithm);
    for (const auto& [name, value] : rq.algorithm_params) {
      given += fmt::format(" {}={}", name, find_param(info.name, info.params, name).value_text(value));
    }
    fmt::print("  parameters  {}\n", given);
  }
  fmt::print("  world        n = {} robots, m = {} boxes, v = {}, W = {}, H = {}\n", m.robots,
             r.initial.state().boxes.size(), c.robot_speed, c.width, c.horizon);
  if (r.provenance) {
    fmt::print("  seeds        master {}, world {:#018x}, optimizer {:#018x}\n", r.provenance->master_seed,
               r.provenance->world_seed, r.optimizer_seed);
  } else {
    fmt::print("  scenario     {} (optimizer seed {:#018x})\n", rq.scenario_file->string(), r.optimizer_seed);
  }
  std::vector<int> steps;
  for (const int s : m.capture_step) {
    if (s >= 0) steps.push_back(s);
  }
  std::sort(steps.begin(), steps.end());
  fmt::print("  steps        {} of {} ({})\n", m.steps, c.horizon,
             m.success ? "success: every goal captured" : "not every goal captured");
  if (steps.empty()) {
    fmt::print("  captured     0/{}\n", m.robots);
  } else {
    fmt::print("  captured     {}/{}, capture step median {} (first {}, last {})\n", m.captured,
               m.robots, steps[steps.size() / 2], steps.front(), steps.back());
  }
  fmt::print("  TPD          {}   sum_i |L_i - P_ideal_i|  (L = {:.1f}, P_ideal = {:.1f})\n",
             m.tpd, std::accumulate(m.path_length.begin(), m.path_length.end(), 0.0),
             std::accumulate(m.ideal_path_length.begin(), m.ideal_path_length.end(), 0.0));
  fmt::print("  AUTD         {}   mean UTD(t) over t = 1..H\n", m.autd);
  fmt::print("  collisions   {}: {} blocked by a box, {} swept by a box, {} robot-robot, {} wall\n",
             m.collisions.total(), m.collisions.box_blocked, m.collisions.box_swept, m.collisions.robot,
             m.collisions.wall);
  fmt::print("  clearance    {} to obstacles, {} between robots (min over the episode)\n",
             m.min_clearance_obstacle, m.min_clearance_robot);
  const double per = std::max(1, m.steps);
  fmt::print("  evaluations  {} ({:.1f} per step)\n", m.evaluations, static_cast<double>(m.evaluations) / per);
  fmt::print("  screen calls {} ({:.1f} per step, each charged {} of an evaluation)\n", m.screens,
             static_cast<double>(m.screens) / per, rq.episode.problem.screen_cost);
  fmt::print("  planning     {:.4f} s thread CPU ({:.3f} ms per step), {:.4f} s wall clock\n",
             m.planning_cpu_seconds, 1e3 * m.planning_cpu_seconds / per, m.planning_seconds);
}

void run_simulate(const SimulateFlags& f) {
  const SimulateRequest rq = make_request(f);
  // Open every output first: an unwritable path fails before any work, and nothing
  // appears unless the whole run succeeds.
  std::vector<std::string> paths;
  auto open = [&paths](const std::string& path, const char* flag) -> std::unique_ptr<AtomicFile> {
    if (path.empty()) return nullptr;
    if (std::find(paths.begin(), paths.end(), path) != paths.end()) {
      throw Error(fmt::format("{}: {} is already another output of this run", flag, path));
    }
    paths.push_back(path);
    return std::make_unique<AtomicFile>(path, flag);
  };
  auto scenario_out = open(f.save_scenario, "--save-scenario");
  auto trajectory_out = open(f.trajectory, "--trajectory");
  auto svg_out = open(f.svg, "--svg");

  const SimulateResult r = simulate(rq);
  if (scenario_out) {
    scenario_out->stream() << scenario_to_toml(r.initial, r.provenance);
  }
  if (trajectory_out) write_trajectory_csv(r.recording, trajectory_out->stream());
  if (svg_out) {
    const std::string title = r.provenance
        ? fmt::format("swarmbench: problem {}, run {}, {}", rq.problem, rq.run, rq.algorithm)
        : fmt::format("swarmbench: {}, {}", rq.scenario_file->filename().string(), rq.algorithm);
    write_episode_svg(r.recording, r.metrics, title, svg_out->stream());
  }
  for (auto* out : {scenario_out.get(), trajectory_out.get(), svg_out.get()}) {
    if (out != nullptr) out->commit();
  }
  print_metrics(rq, r);
}

}  // namespace

void add_simulate(CLI::App& app) {
  auto flags = std::make_shared<SimulateFlags>();
  CLI::App* sub = app.add_subcommand("simulate", "Run one episode and print its metrics");
  add_plugin_option(sub);
  sub->add_option("--problem", flags->problem, "The paper's problem, 1..25 (sets n and m; see `swarmbench problems`)")
      ->capture_default_str();
  sub->add_option("--run", flags->run, "Run index j >= 1; with --problem and --seed it fixes the world")
      ->capture_default_str();
  sub->add_option("--seed", flags->seed, "Master seed, in [0, 2^63 - 1]; world and optimizer seeds derive from it")
      ->capture_default_str();
  sub->add_option("--algorithm", flags->algorithm, "Optimizer (see `swarmbench algorithms`)")
      ->capture_default_str();
  sub->add_option("--param", flags->params,
                  "Algorithm parameter as name=value, repeatable (see `swarmbench algorithms`)");
  sub->add_option("--mode", flags->mode, "Planning mode")
      ->check(CLI::IsMember({"centralized", "decentralized"}))
      ->capture_default_str();
  sub->add_option("--robots", flags->robots, "Override n, robots (1..1000)");
  sub->add_option("--obstacles", flags->obstacles, "Override m, moving boxes (0..100000)");
  sub->add_option("--speed", flags->speed, "Override v, robot speed in units per step (0 < v <= W)");
  sub->add_option("--horizon", flags->horizon, "Override H, the episode's horizon in steps");
  sub->add_option("--budget-per-robot", flags->budget_per_robot,
                  "Evaluations of F per robot in the decision per step (default 80)");
  sub->add_option("--screen-cost", flags->screen_cost,
                  "Evaluations charged per tabu-screen call, 0..1 (default 1: equal accounting)");
  sub->add_option("--scenario", flags->scenario, "Replay the world of a scenario file instead of generating one");
  sub->add_option("--save-scenario", flags->save_scenario, "Write the episode's world (t = 0) as a scenario file");
  sub->add_option("--trajectory", flags->trajectory, "Write every frame as CSV (t,kind,id,x,y,captured)");
  sub->add_option("--svg", flags->svg, "Draw the episode (the paper's Figure 5) as SVG");
  sub->callback([flags] { run_simulate(*flags); });
}

}  // namespace swarmbench::cli
