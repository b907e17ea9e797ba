// swarmbench._core: the C++ engine under the `swarmbench` Python package.
#include <pybind11/pybind11.h>

#include "core/error.hpp"
#include "python/bindings.hpp"
#include "swarmbench/version.hpp"

namespace py = pybind11;

namespace swarmbench::python {
namespace {
PyObject* budget_exhausted = nullptr;
}  // namespace

py::handle budget_exhausted_type() { return budget_exhausted; }

}  // namespace swarmbench::python

PYBIND11_MODULE(_core, m) {
  using namespace swarmbench;
  m.doc() = "swarmbench's engine; use the `swarmbench` package (docs/python.md)";
  m.attr("__version__") = SWARMBENCH_VERSION;
  py::register_exception<Error>(m, "Error", PyExc_ValueError);
  python::budget_exhausted =
      py::register_exception<python::BudgetExhausted>(m, "BudgetExhausted", PyExc_RuntimeError).ptr();
  python::bind_episodes(m);
  python::bind_optimizers(m);
  python::bind_results(m);
}
