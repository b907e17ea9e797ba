// swarmbench.algorithms() and swarmbench.simulate(): the same engine as `swarmbench
// algorithms` and `swarmbench simulate` (experiments/simulate.hpp), with the trajectory as
// NumPy arrays. The GIL is released while an episode runs.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "algorithms/registry.hpp"
#include "core/error.hpp"
#include "experiments/simulate.hpp"
#include "scenarios/generator.hpp"
#include "scenarios/paper_problems.hpp"
#include "python/bindings.hpp"

namespace py = pybind11;

namespace swarmbench {
namespace {

// One episode as Python sees it: the metrics as attributes, the trajectory as arrays.
struct Episode {
  SimulateResult result;
  std::string algorithm;
};

py::list algorithm_listing() {
  py::list out;
  for (const AlgorithmInfo& a : algorithms()) {
    py::list params;
    for (const ParamSpec& p : a.params) {
      params.append(py::dict(py::arg("name") = p.name, py::arg("default") = p.value_text(p.default_value),
                             py::arg("range") = p.range_text(), py::arg("description") = p.description));
    }
    out.append(py::dict(py::arg("name") = a.name, py::arg("kind") = kind_name(a.kind),
                        py::arg("description") = a.description, py::arg("origin") = a.origin(),
                        py::arg("params") = params));
  }
  return out;
}

// A parameter's Python value as the text a command line would give.
std::string param_text(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value) || py::isinstance<py::str>(value)) {
    return py::str(value).cast<std::string>();
  }
  throw Error(fmt::format("params: a value of type {} is not a number, a bool or a choice's name",
                          py::str(py::type::of(value).attr("__name__")).cast<std::string>()));
}

Episode run_simulate(int problem, int run, std::uint64_t seed, const std::string& algorithm, const py::dict& params,
                     std::optional<double> screen_cost, std::optional<int> budget_per_robot, const std::string& mode) {
  SimulateRequest rq;
  if (problem < 1 || problem > paper_problem_count) {
    throw Error(fmt::format("problem: {} is out of range; allowed [1, {}]", problem, paper_problem_count));
  }
  if (run < 1) throw Error(fmt::format("run: {} is out of range; allowed 1 or more", run));
  rq.problem = problem;
  rq.run = run;
  rq.master_seed = seed;
  rq.algorithm = algorithm;
  for (const auto& [name, value] : params) {
    const std::string key = py::str(name).cast<std::string>();
    rq.algorithm_params[key] = param_value(algorithm, key, param_text(value));
  }
  if (mode != "centralized" && mode != "decentralized") {
    throw Error(fmt::format("mode: '{}' is not a planning mode; allowed centralized, decentralized", mode));
  }
  rq.episode.mode = mode == "decentralized" ? PlanningMode::decentralized : PlanningMode::centralized;
  if (budget_per_robot) rq.episode.problem.budget_per_robot = *budget_per_robot;
  if (screen_cost) {
    if (!(*screen_cost >= 0.0 && *screen_cost <= 1.0)) {
      throw Error(fmt::format("screen_cost: {} is out of range; allowed [0, 1]", *screen_cost));
    }
    rq.episode.problem.screen_cost = *screen_cost;
  }
  request_planning(rq);  // a bad algorithm or parameter fails before any work
  rq.scenario = paper_problem(rq.problem);
  rq.scenario.validate();
  std::optional<SimulateResult> result;
  {
    py::gil_scoped_release unlocked;
    result = simulate(rq);
  }
  return Episode{std::move(*result), algorithm};
}

// frames x count x 2 positions, from each frame's vector of `member`.
py::array_t<double> positions(const Recording& r, std::vector<Vec2> Frame::*member) {
  const std::size_t frames = r.frames.size();
  const std::size_t count = frames > 0 ? (r.frames.front().*member).size() : 0;
  py::array_t<double> out({frames, count, std::size_t{2}});
  auto a = out.mutable_unchecked<3>();
  for (std::size_t t = 0; t < frames; ++t) {
    const std::vector<Vec2>& v = r.frames[t].*member;
    for (std::size_t i = 0; i < count; ++i) {
      a(t, i, 0) = v[i].x();
      a(t, i, 1) = v[i].y();
    }
  }
  return out;
}

py::array_t<std::uint8_t> captured(const Recording& r) {
  const std::size_t frames = r.frames.size();
  const std::size_t count = frames > 0 ? r.frames.front().captured.size() : 0;
  py::array_t<std::uint8_t> out({frames, count});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t t = 0; t < frames; ++t) {
    for (std::size_t i = 0; i < count; ++i) a(t, i) = r.frames[t].captured[i];
  }
  return out;
}

// Every collision event by kind: rows of (step, robot, other, blocked).
py::dict collision_events(const Recording& r) {
  py::dict out;
  for (const CollisionKind kind :
       {CollisionKind::box_blocked, CollisionKind::box_swept, CollisionKind::robot, CollisionKind::wall}) {
    std::vector<std::array<int, 4>> rows;
    for (const Collision& c : r.collisions) {
      if (c.kind == kind) rows.push_back({c.step, c.robot, c.other, c.blocked ? 1 : 0});
    }
    py::array_t<int> a({rows.size(), std::size_t{4}});
    auto m = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < rows.size(); ++i) {
      for (std::size_t j = 0; j < 4; ++j) m(i, j) = rows[i][j];
    }
    out[collision_kind_name(kind)] = a;
  }
  return out;
}

template <typename T>
py::array_t<T> array_of(const std::vector<T>& v) {
  return py::array_t<T>(static_cast<py::ssize_t>(v.size()), v.data());
}

}  // namespace

void python::bind_episodes(py::module_& m) {

  py::class_<Episode>(m, "Episode", "One episode: its metrics as attributes, its trajectory as NumPy arrays")
      .def_property_readonly("algorithm", [](const Episode& e) { return e.algorithm; })
      .def_property_readonly("tpd", [](const Episode& e) { return e.result.metrics.tpd; })
      .def_property_readonly("autd", [](const Episode& e) { return e.result.metrics.autd; })
      .def_property_readonly("success", [](const Episode& e) { return e.result.metrics.success; })
      .def_property_readonly("robots", [](const Episode& e) { return e.result.metrics.robots; })
      .def_property_readonly("captured_robots", [](const Episode& e) { return e.result.metrics.captured; })
      .def_property_readonly("steps", [](const Episode& e) { return e.result.metrics.steps; })
      .def_property_readonly("evaluations", [](const Episode& e) { return e.result.metrics.evaluations; })
      .def_property_readonly("screens", [](const Episode& e) { return e.result.metrics.screens; })
      .def_property_readonly("optimizer_seed", [](const Episode& e) { return e.result.optimizer_seed; })
      .def_property_readonly("collisions",
                             [](const Episode& e) {
                               const CollisionCounts& c = e.result.metrics.collisions;
                               return py::dict(py::arg("box_blocked") = c.box_blocked, py::arg("box_swept") = c.box_swept,
                                               py::arg("robot") = c.robot, py::arg("wall") = c.wall);
                             })
      .def_property_readonly("path_length", [](const Episode& e) { return array_of(e.result.metrics.path_length); })
      .def_property_readonly("ideal_path_length",
                             [](const Episode& e) { return array_of(e.result.metrics.ideal_path_length); })
      .def_property_readonly("capture_step", [](const Episode& e) { return array_of(e.result.metrics.capture_step); })
      .def_property_readonly("utd", [](const Episode& e) { return array_of(e.result.metrics.utd); })
      .def_property_readonly("positions", [](const Episode& e) { return positions(e.result.recording, &Frame::robots); },
                             "robot positions, frames x robots x 2")
      .def_property_readonly("goals", [](const Episode& e) { return positions(e.result.recording, &Frame::goals); })
      .def_property_readonly("boxes", [](const Episode& e) { return positions(e.result.recording, &Frame::boxes); },
                             "box centres, frames x boxes x 2")
      .def_property_readonly("box_sides", [](const Episode& e) { return array_of(e.result.recording.box_sides); })
      .def_property_readonly("captured", [](const Episode& e) { return captured(e.result.recording); },
                             "1 where a robot has captured its goal, frames x robots")
      .def_property_readonly("collision_events", [](const Episode& e) { return collision_events(e.result.recording); },
                             "by kind: rows of (step, robot, other, blocked)")
      .def("__repr__", [](const Episode& e) {
        return fmt::format("<swarmbench.Episode {}: TPD {}, AUTD {}, {} steps>", e.algorithm, e.result.metrics.tpd,
                           e.result.metrics.autd, e.result.metrics.steps);
      });

  m.def("algorithms", &algorithm_listing,
        "Every registered algorithm, as `swarmbench algorithms` lists them: name, kind, description, origin, params");
  m.def("simulate", &run_simulate,
        "One episode of one of the paper's problems, as `swarmbench simulate` runs it (the same numbers, bit for bit)",
        py::kw_only(), py::arg("problem") = 1, py::arg("run") = 1, py::arg("seed") = 1, py::arg("algorithm") = "greedy",
        py::arg("params") = py::dict(), py::arg("screen_cost") = py::none(), py::arg("budget_per_robot") = py::none(),
        py::arg("mode") = "centralized");
}

}  // namespace swarmbench
