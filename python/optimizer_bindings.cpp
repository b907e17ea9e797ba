// Optimizers written in Python, under the same meter as the C++ ones.
//
// A Python algorithm is registered in the C++ registry like a plugin's: its factory is
// called with the validated parameters and returns an object whose
// minimize(evaluator, warm_start, rng) the episode calls at every decision. The
// Evaluator handed to Python is a view of the C++ Evaluator of that decision, so the
// budget is the C++ one: a batch is cut at what it affords, and a call past it raises
// BudgetExhausted (which, escaping minimize, just ends the decision). The view is dead
// once minimize returns. rng is a numpy.random.Generator seeded from the framework's Rng
// stream, so a run is a pure function of its seeds. Any other Python exception becomes
// a swarmbench::Error naming its type and message: the task fails, the run goes on.
//
// Threads: the GIL is held while Python code runs and released while the C++ objective
// evaluates a batch, so runs on several threads overlap their evaluations (and NumPy's
// own GIL-free work) but not their Python code.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "algorithms/registry.hpp"
#include "core/error.hpp"
#include "core/optimizer.hpp"
#include "python/bindings.hpp"

namespace py = pybind11;

namespace swarmbench::python {
namespace {

// "ZeroDivisionError: division by zero (at opt.py:12)", with the GIL held.
std::string describe(py::error_already_set& e) {
  std::string text = py::str(py::handle(e.type()).attr("__name__")).cast<std::string>();
  const std::string message = py::str(e.value()).cast<std::string>();
  if (!message.empty()) text += ": " + message;
  if (e.trace()) {
    try {
      const py::list frames = py::module_::import("traceback").attr("extract_tb")(e.trace());
      if (!frames.empty()) {
        const py::handle last = frames[frames.size() - 1];
        text += fmt::format(" (at {}:{})", py::str(last.attr("filename")).cast<std::string>(),
                            last.attr("lineno").cast<int>());
      }
    } catch (py::error_already_set&) {
    }
  }
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';  // one line
  }
  return text;
}

// The C++ Evaluator of one decision, as Python sees it.
class EvaluatorView {
 public:
  explicit EvaluatorView(std::shared_ptr<Evaluator*> target) : target_(std::move(target)) {}

  py::array_t<double> evaluate(const py::array_t<double, py::array::f_style | py::array::forcecast>& X) {
    Evaluator& ev = get();
    if (X.ndim() != 1 && X.ndim() != 2) {
      throw py::value_error(fmt::format("evaluate: X has {} dimensions; expected (dimension, candidates) = ({}, m)",
                                        X.ndim(), ev.dimension()));
    }
    const py::ssize_t rows = X.shape(0);
    const py::ssize_t cols = X.ndim() == 2 ? X.shape(1) : 1;
    if (rows != ev.dimension()) {
      throw py::value_error(fmt::format("evaluate: X has {} rows; expected the dimension {} (columns are candidates)",
                                        rows, ev.dimension()));
    }
    if (cols > 0 && ev.remaining() == 0) throw BudgetExhausted(spent(ev, "evaluation"));
    const Eigen::Map<const Eigen::MatrixXd> batch(X.data(), rows, cols);
    Eigen::VectorXd f;
    std::size_t n = 0;
    std::string refused;
    {
      py::gil_scoped_release unlocked;
      try {
        n = ev.evaluate(batch, f);
      } catch (const std::logic_error& e) {  // a candidate outside the bounds, or not finite
        refused = e.what();
      }
    }
    if (!refused.empty()) throw py::value_error(fmt::format("evaluate: {}", refused));
    return py::array_t<double>(static_cast<py::ssize_t>(n), f.data());
  }

  bool is_tabu(const py::array_t<double, py::array::forcecast>& x) {
    Evaluator& ev = get();
    if (x.ndim() != 1 || x.shape(0) != ev.dimension()) {
      throw py::value_error(fmt::format("is_tabu: x must be one candidate of shape ({},)", ev.dimension()));
    }
    if (!ev.has_screen()) throw py::value_error("is_tabu: this objective has no tabu screen (see has_screen)");
    if (!ev.can_screen()) throw BudgetExhausted(spent(ev, "screen call"));
    const Eigen::Map<const Eigen::VectorXd> candidate(x.data(), x.shape(0));
    return ev.is_tabu(candidate);
  }

  Evaluator& get() const {
    if (*target_ == nullptr) {
      throw py::value_error("evaluator: used after its minimize() returned; an Evaluator lives for one decision");
    }
    return **target_;
  }

 private:
  static std::string spent(const Evaluator& ev, const char* what) {
    return fmt::format("the budget of {} is spent ({} evaluations, {} screen calls at {} each); no {} is left",
                       ev.budget(), ev.used(), ev.screened(), ev.screen_cost(), what);
  }
  std::shared_ptr<Evaluator*> target_;
};

py::array_t<double> read_only(const Eigen::Ref<const Eigen::MatrixXd>& m, bool matrix) {
  py::array_t<double> out = matrix ? py::array_t<double>({m.rows(), m.cols()}, {sizeof(double), sizeof(double) * m.rows()})
                                   : py::array_t<double>(m.rows());
  std::copy(m.data(), m.data() + m.size(), out.mutable_data());
  out.attr("setflags")(py::arg("write") = false);
  return out;
}

// One declared parameter of a Python algorithm: its spec, and whether Python gets it
// as a bool (a flag) or a choice's name.
struct PythonParam {
  ParamSpec spec;
  bool flag = false;
};

// A registration: the factory and its parameters. Never freed: it lives as long as the
// registry, past the interpreter's own end.
struct PythonAlgorithm {
  py::object factory;
  std::vector<PythonParam> params;
};

class PythonOptimizer final : public Optimizer {
 public:
  PythonOptimizer(const PythonAlgorithm& algorithm, const Params& p) : name_(p.algorithm()), values_(p.values()) {
    py::gil_scoped_acquire locked;
    py::dict kwargs;
    for (const PythonParam& q : algorithm.params) {
      const double v = p[q.spec.name];
      if (q.flag) {
        kwargs[q.spec.name.c_str()] = py::bool_(v == 1.0);
      } else if (q.spec.kind == ParamKind::choice) {
        kwargs[q.spec.name.c_str()] = q.spec.choices[static_cast<std::size_t>(v)];
      } else if (q.spec.kind == ParamKind::integer) {
        kwargs[q.spec.name.c_str()] = static_cast<long long>(v);
      } else {
        kwargs[q.spec.name.c_str()] = v;
      }
    }
    try {
      instance_ = algorithm.factory(**kwargs);
    } catch (py::error_already_set& e) {
      throw Error(fmt::format("{}: its factory raised {}", name_, describe(e)));
    }
    if (!py::hasattr(instance_, "minimize")) {
      throw Error(fmt::format("{}: its factory returned a {}, which has no minimize(evaluator, warm_start, rng)", name_,
                              py::str(py::type::of(instance_).attr("__name__")).cast<std::string>()));
    }
  }
  ~PythonOptimizer() override {
    py::gil_scoped_acquire locked;
    instance_ = py::object();
  }
  PythonOptimizer(const PythonOptimizer&) = delete;
  PythonOptimizer& operator=(const PythonOptimizer&) = delete;

  std::string name() const override { return name_; }
  ParamValues parameters() const override { return values_; }

  void minimize(Evaluator& evaluator, const Eigen::MatrixXd& warm_start, Rng& rng) override {
    const std::uint64_t seed = rng.next_u64();
    py::gil_scoped_acquire locked;
    auto target = std::make_shared<Evaluator*>(&evaluator);
    struct Detach {  // the view dies with the decision, however minimize ends
      std::shared_ptr<Evaluator*> t;
      ~Detach() { *t = nullptr; }
    } detach{target};
    try {
      const py::object generator = py::module_::import("numpy.random").attr("default_rng")(seed);
      instance_.attr("minimize")(EvaluatorView(target), read_only(warm_start, true), generator);
    } catch (py::error_already_set& e) {
      if (e.matches(budget_exhausted_type())) return;  // asked past the budget: the decision is over
      throw Error(fmt::format("{}: minimize raised {}", name_, describe(e)));
    }
  }

  void check_budget(std::size_t budget) const override {
    py::gil_scoped_acquire locked;
    if (!py::hasattr(instance_, "check_budget")) return;
    try {
      instance_.attr("check_budget")(budget);
    } catch (py::error_already_set& e) {
      if (e.matches(PyExc_ValueError)) throw Error(py::str(e.value()).cast<std::string>());
      throw Error(fmt::format("{}: check_budget raised {}", name_, describe(e)));
    }
  }

 private:
  std::string name_;
  ParamValues values_;
  py::object instance_;
};

// (name, kind, default, lo, hi, choices, description) as the package passes them.
using ParamTuple = std::tuple<std::string, std::string, double, double, double, std::vector<std::string>, std::string>;

void register_python_algorithm(const std::string& name, py::object factory, const std::vector<ParamTuple>& params,
                               const std::string& description, const std::string& identity, const std::string& version,
                               const std::string& sha256) {
  auto* algorithm = new PythonAlgorithm{std::move(factory), {}};
  AlgorithmInfo info;
  info.name = name;
  info.description = description;
  info.kind = AlgorithmKind::searcher;
  for (const auto& [pname, kind, dflt, lo, hi, choices, meaning] : params) {
    PythonParam q;
    q.spec.name = pname;
    q.spec.description = meaning;
    q.spec.default_value = dflt;
    q.spec.range = Range::closed(lo, hi);
    q.spec.kind = kind == "real" ? ParamKind::real : kind == "choice" ? ParamKind::choice : ParamKind::integer;
    q.spec.choices = choices;
    q.flag = kind == "flag";
    info.params.push_back(q.spec);
    algorithm->params.push_back(std::move(q));
  }
  info.make_searcher = [algorithm](const Params& p) -> OptimizerPtr {
    return std::make_unique<PythonOptimizer>(*algorithm, p);
  };
  info.plugin = PluginId{identity, version, sha256};
  try {
    register_algorithm(std::move(info));
  } catch (...) {
    delete algorithm;  // called from Python: the GIL is held
    throw;
  }
}

}  // namespace

void bind_optimizers(py::module_& m) {
  py::class_<EvaluatorView>(m, "Evaluator",
                            "The meter of one decision: every evaluation and screen call is charged to one budget")
      .def("evaluate", &EvaluatorView::evaluate, py::arg("X"),
           "F at each column of X (dimension x m): a 1-D array of the values of the first columns the budget "
           "affords; BudgetExhausted when it affords none")
      .def("is_tabu", &EvaluatorView::is_tabu, py::arg("x"),
           "Whether x is tabu (a move into a known hazard), charged screen_cost; BudgetExhausted past the budget")
      .def_property_readonly("dimension", [](const EvaluatorView& v) { return v.get().dimension(); })
      .def_property_readonly("lower", [](const EvaluatorView& v) { return read_only(v.get().lower(), false); })
      .def_property_readonly("upper", [](const EvaluatorView& v) { return read_only(v.get().upper(), false); })
      .def_property_readonly("budget", [](const EvaluatorView& v) { return v.get().budget(); })
      .def_property_readonly("remaining", [](const EvaluatorView& v) { return v.get().remaining(); },
                             "evaluations the budget still affords")
      .def_property_readonly("used", [](const EvaluatorView& v) { return v.get().used(); })
      .def_property_readonly("screened", [](const EvaluatorView& v) { return v.get().screened(); })
      .def_property_readonly("screen_cost", [](const EvaluatorView& v) { return v.get().screen_cost(); })
      .def_property_readonly("has_screen", [](const EvaluatorView& v) { return v.get().has_screen(); })
      .def_property_readonly("can_screen", [](const EvaluatorView& v) { return v.get().can_screen(); })
      .def_property_readonly("best_f",
                             [](const EvaluatorView& v) -> py::object {
                               const Evaluator& e = v.get();
                               return e.has_best() ? py::object(py::float_(e.best_f())) : py::object(py::none());
                             })
      .def_property_readonly("best_x", [](const EvaluatorView& v) -> py::object {
        const Evaluator& e = v.get();
        return e.has_best() ? py::object(read_only(e.best_x(), false)) : py::object(py::none());
      });
  m.def("register_python_algorithm", &register_python_algorithm, py::arg("name"), py::arg("factory"),
        py::arg("params"), py::arg("description"), py::arg("identity"), py::arg("version"), py::arg("sha256"));
}

}  // namespace swarmbench::python
