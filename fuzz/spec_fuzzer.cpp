// libFuzzer target for the experiment-spec parser (TOML parsing, validation and
// expansion). Any input must either parse or throw swarmbench::Error; a crash, a hang or
// a sanitizer report is a bug. Build and run with scripts/fuzz (docs/experiments.md).
// At most 10^5 tasks: validating each of 10^7 conditions is legitimate work, and would
// read as a hang under the sanitizers; the limit's own path is in the regressions.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "experiments/spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const swarmbench::ExperimentSpec spec =
        swarmbench::parse_spec(std::string(reinterpret_cast<const char*>(data), size), "fuzz.toml", 100'000);
    if (spec.task_count() > 0) (void)spec.task(spec.task_count() - 1);
  } catch (const swarmbench::Error&) {
    // a clear refusal is the right answer to a bad spec
  }
  return 0;
}
