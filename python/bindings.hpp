#pragma once
// The pieces of the `swarmbench._core` extension (python/module.cpp assembles them); the
// pure-Python package `swarmbench` (python/swarmbench/) is its public face.
#include <stdexcept>

#include <pybind11/pybind11.h>

namespace swarmbench::python {

// Raised into Python (as swarmbench.BudgetExhausted) when an optimizer asks the
// Evaluator for an evaluation or a screen call the budget no longer affords.
struct BudgetExhausted : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// The Python class of BudgetExhausted, set when the module loads.
pybind11::handle budget_exhausted_type();

void bind_episodes(pybind11::module_& m);    // algorithms(), simulate(), Episode
void bind_optimizers(pybind11::module_& m);  // Evaluator, register_python_algorithm()
void bind_results(pybind11::module_& m);     // command_line(), read_table(), spec_toml()

}  // namespace swarmbench::python
