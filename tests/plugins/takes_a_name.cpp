// Test plugin: registers a name that is already taken (pso); loading it must fail whole.
#include "algorithms/plugin.hpp"
#include "algorithms/baselines.hpp"

using namespace swarmbench;

SWARMBENCH_PLUGIN("takes-a-name", "0.1") {
  registrar.add(searcher<RandomSearch>("not-taken", "random search", ParamDeclaration<RandomSettings>()));
  registrar.add(searcher<RandomSearch>("pso", "random search under a taken name", ParamDeclaration<RandomSettings>()));
}
