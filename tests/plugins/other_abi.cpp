// Test plugin: built as if against another swarmbench (its ABI string differs); it must
// be refused before it registers anything.
#include "swarmbench/version.hpp"
#undef SWARMBENCH_VERSION
#define SWARMBENCH_VERSION "0.0.0-other"
#include "algorithms/plugin.hpp"

SWARMBENCH_PLUGIN("other-abi", "0.1") {}
