#pragma once
// An experiment's missing tasks run across the processes of an MPI job:
//
//   mpirun -np N swarmbench run SPEC --mpi --db FILE
//
// Rank 0 coordinates: it alone opens and writes the results database (the same Store,
// with the same per-run transactions, resume and refusals as a local run), hands out
// task ids one request at a time, and stores each result as it arrives. Every other
// rank is a worker: it keeps one task more than it has threads (so no thread waits for
// a reply), asks for more as they finish, runs them on its own TBB arena, and sends back each result (experiments/task_codec.hpp) as soon as it
// is done, so fast and slow tasks balance. A task is a pure function of (spec, id), so
// the stored values are bit for bit those of a local run. Rank 0 waits by polling with
// short sleeps, never by spinning a core.
//
// Faults: MPI's default error handler ends the job when a rank dies; runs stored by
// then stay stored, and rerunning the same command runs only the missing tasks. A task
// that throws is recorded as failed (Store::save_failure), no new task is handed out,
// and rank 0 reports the first failure once the workers have finished what they hold.
//
// In a build without MPI, MpiSession's constructor throws Error naming the flag.
#include <atomic>
#include <cstddef>
#include <string>
#include <vector>

#include "experiments/runner.hpp"
#include "experiments/spec.hpp"
#include "experiments/store.hpp"

namespace swarmbench {

// MPI_Init_thread on construction, MPI_Finalize on destruction; one per process.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  // Throws Error when the job has a single rank: rank 0 runs no task.
  void require_workers() const;
  int size() const { return size_; }
  // Worker ranks on this rank's node (MPI_COMM_TYPE_SHARED), this one included if it
  // is a worker: rank 0 mostly sleeps, so it takes no core from them.
  int workers_on_node() const { return node_workers_; }
  // Every rank calls it; rank 0 gives `ok`, and all return it (a failure on rank 0
  // before the sweep, such as a refused database, ends the workers quietly).
  bool agree(bool ok) const;
  // Every rank calls it with its spec's hash ("" when it could not read the spec);
  // true when rank 0 has one and every rank has the same.
  bool same_spec(const std::string& hash) const;

 private:
  int rank_ = 0;
  int size_ = 1;
  int node_workers_ = 1;
};

struct WorkerStats {
  int rank = 0;
  std::string host;
  std::size_t tasks = 0;
  double cpu_seconds = 0.0;   // the worker process's CPU time
  double wall_seconds = 0.0;
};

struct MpiRunSummary {
  RunSummary run;                    // as a local run's
  std::vector<WorkerStats> workers;  // one per worker rank
  double coordinator_cpu_seconds = 0.0;
};

// Collective: every rank calls it. On rank 0 `store` is the open database and the
// summary is filled; on the workers `store` is null and the summary is empty.
// `options.threads` is per worker (0: this node's cores over its ranks). Rethrows the
// first task failure on rank 0, after every worker has finished.
MpiRunSummary run_experiment_mpi(const MpiSession& mpi, const ExperimentSpec& spec, Store* store,
                                 const RunOptions& options, const std::atomic<bool>& stop);

}  // namespace swarmbench
