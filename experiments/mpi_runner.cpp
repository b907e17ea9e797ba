#include "experiments/mpi_runner.hpp"

#include <mpi.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <deque>
#include <exception>
#include <optional>
#include <thread>

#include <fmt/format.h>
#include <tbb/concurrent_queue.h>
#include <tbb/task_arena.h>

#include "algorithms/registry.hpp"
#include "core/error.hpp"
#include "experiments/progress.hpp"
#include "experiments/task_codec.hpp"

namespace swarmbench {
namespace {

enum Tag : int { request = 1, tasks = 2, result = 3, failure = 4, done = 5 };

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Waiting without spinning: a short sleep that grows while nothing arrives.
class Backoff {
 public:
  void idle() {
    std::this_thread::sleep_for(std::chrono::microseconds(wait_));
    wait_ = std::min(wait_ * 2, 500);
  }
  void busy() { wait_ = 20; }

 private:
  int wait_ = 20;
};

void send_bytes(const std::string& bytes, int to, Tag tag) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

std::string receive_bytes(const MPI_Status& status) {
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string bytes(static_cast<std::size_t>(count), '\0');
  MPI_Recv(bytes.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return bytes;
}

// Fields joined by '\n'; the last one may hold anything.
std::string joined(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "\n" : "") + fields[i];
  return out;
}
std::vector<std::string> split(const std::string& s, std::size_t fields) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (out.size() + 1 < fields) {
    const std::size_t end = s.find('\n', start);
    if (end == std::string::npos) break;
    out.push_back(s.substr(start, end - start));
    start = end + 1;
  }
  out.push_back(s.substr(start));
  if (out.size() != fields) throw Error("--mpi: a malformed message from a worker");
  return out;
}

// The tasks not stored yet, in id order.
std::deque<std::uint64_t> unfinished_tasks(const std::vector<bool>& finished) {
  std::deque<std::uint64_t> queue;
  for (std::size_t id = 0; id < finished.size(); ++id) {
    if (!finished[id]) queue.push_back(id);
  }
  return queue;
}

// A worker's request (how many ids it wants): ids off the front of the queue, none once
// stopped. An empty list means no more work for this worker.
void hand_out_tasks(const std::string& request_bytes, int to, std::deque<std::uint64_t>& queue,
                    const std::atomic<bool>& stop) {
  int wanted = 0;
  if (request_bytes.size() == sizeof wanted) std::memcpy(&wanted, request_bytes.data(), sizeof wanted);
  std::vector<std::uint64_t> ids;
  while (!stop.load() && !queue.empty() && static_cast<int>(ids.size()) < wanted) {
    ids.push_back(queue.front());
    queue.pop_front();
  }
  MPI_Send(ids.data(), static_cast<int>(ids.size()), MPI_UINT64_T, to, tasks, MPI_COMM_WORLD);
}

// The failed tasks reported: the first one's line, and how many failed.
struct ReportedFailures {
  std::string first;
  std::size_t count = 0;
};

// A worker's failure message (id, host, message): stored, and counted in `failures`.
void store_reported_failure(const ExperimentSpec& spec, Store& store, const std::string& bytes, int from,
                            ReportedFailures& failures) {
  const std::vector<std::string> f = split(bytes, 3);
  const std::size_t id = std::stoull(f[0]);
  store.save_failure(id, f[2], f[1]);
  if (failures.count++ == 0) {
    const Task t = spec.task(id);
    failures.first = fmt::format("task {} ({}, {}, run {}) on rank {} ({}): {}", t.id, spec.condition(t.condition).label,
                                 spec.variant(t.variant).label, t.run, from, f[1], f[2]);
  }
}

MpiRunSummary coordinate(const MpiSession& mpi, const ExperimentSpec& spec, Store& store, const RunOptions& options,
                         const std::atomic<bool>& stop) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  const std::vector<bool> finished = store.finished();
  std::deque<std::uint64_t> queue = unfinished_tasks(finished);
  MpiRunSummary out;
  out.run.total = finished.size();
  out.run.stored_before = finished.size() - queue.size();
  Progress progress(spec.name, task_weights(spec), finished, options.progress, options.progress_period);
  ReportedFailures failures;
  int active = mpi.size() - 1;
  Backoff backoff;
  while (active > 0) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      backoff.idle();
      continue;
    }
    backoff.busy();
    const int from = status.MPI_SOURCE;
    const std::string bytes = receive_bytes(status);
    switch (status.MPI_TAG) {
      case request:
        hand_out_tasks(bytes, from, queue, stop);
        break;
      case result: {
        TaskResult r = decode_task_result(bytes);
        r.plugin = find_algorithm(spec.variant_algorithm(r.task.variant)).plugin;  // loaded here as on the workers
        store.save(r);
        ++out.run.completed;
        progress.tick(r.task.id, r.wall_seconds);
        break;
      }
      case failure:
        store_reported_failure(spec, store, bytes, from, failures);
        break;
      case done: {
        const std::vector<std::string> f = split(bytes, 4);  // tasks, cpu, wall, host
        out.workers.push_back({from, f[3], std::stoull(f[0]), std::stod(f[1]), std::stod(f[2])});
        --active;
        break;
      }
      default:
        throw Error(fmt::format("--mpi: an unknown message (tag {}) from rank {}", status.MPI_TAG, from));
    }
  }
  progress.finish();
  std::sort(out.workers.begin(), out.workers.end(), [](const auto& a, const auto& b) { return a.rank < b.rank; });
  out.coordinator_cpu_seconds = process_cpu_seconds() - cpu_start;
  out.run.interrupted = out.run.stored_before + out.run.completed < out.run.total;
  out.run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (failures.count > 0) throw Error(failed_tasks_message(failures.first, failures.count));
  return out;
}

// What a worker's thread leaves for the worker's MPI loop.
struct Outcome {
  std::size_t id = 0;
  bool ok = false;
  std::string bytes;  // the encoded result, or the failure's message
};

// --threads, else this node's cores over its workers.
int worker_threads(const MpiSession& mpi, const RunOptions& options) {
  const int hardware = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  return options.threads > 0 ? options.threads : std::max(1, hardware / std::max(1, mpi.workers_on_node()));
}

// When rank 0's list of task ids has arrived: each id enqueued on the arena, and their
// count (0: no more work). Nothing yet: nullopt.
std::optional<std::size_t> receive_tasks(tbb::task_arena& arena, const ExperimentSpec& spec, const RunOptions& options,
                                         tbb::concurrent_queue<Outcome>& outcomes) {
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(0, tasks, MPI_COMM_WORLD, &flag, &status);
  if (!flag) return std::nullopt;
  int count = 0;
  MPI_Get_count(&status, MPI_UINT64_T, &count);
  std::vector<std::uint64_t> ids(static_cast<std::size_t>(count));
  MPI_Recv(ids.data(), count, MPI_UINT64_T, 0, tasks, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  for (const std::uint64_t id : ids) {
    arena.enqueue([&spec, &options, &outcomes, id] {
      Outcome o;
      o.id = static_cast<std::size_t>(id);
      try {
        o.bytes = encode_task_result(run_task(spec, o.id, options.trajectories));
        o.ok = true;
      } catch (const std::exception& e) {
        o.bytes = e.what();
      }
      outcomes.push(std::move(o));
    });
  }
  return ids.size();
}

// Every finished task's result or failure to rank 0; how many were sent.
std::size_t send_outcomes(tbb::concurrent_queue<Outcome>& outcomes, const std::string& host) {
  std::size_t sent = 0;
  Outcome o;
  while (outcomes.try_pop(o)) {
    ++sent;
    if (o.ok) {
      send_bytes(o.bytes, 0, result);
    } else {
      send_bytes(joined({std::to_string(o.id), host, o.bytes}), 0, failure);
    }
  }
  return sent;
}

void work(const MpiSession& mpi, const ExperimentSpec& spec, const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  const int threads = worker_threads(mpi, options);
  const std::string host = host_name();
  tbb::task_arena arena(threads);
  // One task more than threads: the next one waits in the arena while a request
  // travels, so no thread idles for a round trip.
  const int slots = threads + 1;
  tbb::concurrent_queue<Outcome> outcomes;
  int in_flight = 0;
  bool asked = false;
  bool no_more = false;
  std::size_t ran = 0;
  Backoff backoff;
  while (true) {
    bool busy = false;
    if (!no_more && !asked && in_flight < slots) {
      const int wanted = slots - in_flight;
      MPI_Send(&wanted, sizeof wanted, MPI_CHAR, 0, request, MPI_COMM_WORLD);
      asked = true;
    }
    if (const std::optional<std::size_t> got = receive_tasks(arena, spec, options, outcomes)) {
      in_flight += static_cast<int>(*got);
      asked = false;
      no_more = *got == 0;
      busy = true;
    }
    const std::size_t sent = send_outcomes(outcomes, host);
    in_flight -= static_cast<int>(sent);
    ran += sent;
    busy = busy || sent > 0;
    if (no_more && in_flight == 0) break;
    if (busy) {
      backoff.busy();
    } else {
      backoff.idle();
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  send_bytes(joined({std::to_string(ran), fmt::format("{:.17g}", process_cpu_seconds() - cpu_start),
                     fmt::format("{:.17g}", wall), host}),
             0, done);
}

}  // namespace

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
  const int worker = rank_ == 0 ? 0 : 1;
  MPI_Allreduce(&worker, &node_workers_, 1, MPI_INT, MPI_SUM, node);
  MPI_Comm_free(&node);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

bool MpiSession::agree(bool ok) const {
  int value = ok ? 1 : 0;
  MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return value != 0;
}

bool MpiSession::same_spec(const std::string& hash) const {
  std::string mine = hash;
  mine.resize(64, ' ');
  std::string root = mine;
  MPI_Bcast(root.data(), 64, MPI_CHAR, 0, MPI_COMM_WORLD);
  const int same = root == mine && hash.size() > 0 && root != std::string(64, ' ') ? 1 : 0;
  int all = 0;
  MPI_Allreduce(&same, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return all != 0;
}

void MpiSession::require_workers() const {
  if (size_ < 2) {
    throw Error("--mpi: this job has 1 rank; allowed 2 or more (rank 0 stores, the others run tasks): "
                "mpirun -np 3 swarmbench run SPEC --mpi");
  }
}

MpiRunSummary run_experiment_mpi(const MpiSession& mpi, const ExperimentSpec& spec, Store* store,
                                 const RunOptions& options, const std::atomic<bool>& stop) {
  mpi.require_workers();
  if (mpi.rank() == 0) return coordinate(mpi, spec, *store, options, stop);
  work(mpi, spec, options);
  return {};
}

}  // namespace swarmbench
