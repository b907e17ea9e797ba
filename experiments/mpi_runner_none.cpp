// The MPI runner of a build that found no MPI: --mpi says so.
#include "core/error.hpp"
#include "experiments/mpi_runner.hpp"

namespace swarmbench {

MpiSession::MpiSession() {
  throw Error("--mpi: this build of swarmbench has no MPI; install Debian's libopenmpi-dev and openmpi-bin "
              "(scripts/install-deps) and rebuild");
}
MpiSession::~MpiSession() = default;
void MpiSession::require_workers() const {}
bool MpiSession::agree(bool ok) const { return ok; }
bool MpiSession::same_spec(const std::string&) const { return true; }

MpiRunSummary run_experiment_mpi(const MpiSession&, const ExperimentSpec&, Store*, const RunOptions&,
                                 const std::atomic<bool>&) {
  throw Error("--mpi: this build of swarmbench has no MPI");
}

}  // namespace swarmbench
