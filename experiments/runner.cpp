#include "experiments/runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "algorithms/registry.hpp"
#include "core/error.hpp"
#include "experiments/progress.hpp"
#include "experiments/simulate.hpp"

namespace swarmbench {

std::string failed_tasks_message(const std::string& first, std::size_t failed) {
  if (failed <= 1) return first;
  return fmt::format("{} (and {} more failed tasks; every failure is in the database's failures table, and `report` "
                     "lists them)", first, failed - 1);
}

ConvergenceRequest convergence_request(const ExperimentSpec& spec, std::size_t variant) {
  ConvergenceRequest c;
  if (spec.convergence_every == 0 || find_algorithm(spec.variant_algorithm(variant)).kind != AlgorithmKind::searcher) {
    return c;
  }
  c.every = spec.convergence_every;
  c.solver = static_cast<int>(variant);
  for (std::size_t j = 0; j < spec.variant_count(); ++j) {
    if (j == variant || find_algorithm(spec.variant_algorithm(j)).kind != AlgorithmKind::searcher) continue;
    AlgorithmVariant v = spec.variant(j);
    c.probes.push_back({static_cast<int>(j), std::move(v.algorithm), std::move(v.params)});
  }
  return c;
}

TaskResult run_task(const ExperimentSpec& spec, std::size_t id, bool trajectories) {
  const auto start = std::chrono::steady_clock::now();
  const Task task = spec.task(id);
  const Condition c = spec.condition(task.condition);
  const AlgorithmVariant v = spec.variant(task.variant);
  SimulateRequest rq;
  rq.problem = c.problem;
  rq.run = task.run;
  rq.master_seed = spec.master_seed;
  rq.algorithm = v.algorithm;
  rq.algorithm_params = v.params;
  rq.scenario = c.scenario;
  rq.episode = c.episode;
  rq.episode.numerics = spec.numerics;
  rq.convergence = convergence_request(spec, task.variant);
  SimulateResult r = simulate(rq);
  TaskResult out;
  out.task = task;
  out.world_seed = r.provenance->world_seed;
  out.optimizer_seed = r.optimizer_seed;
  out.metrics = std::move(r.metrics);
  out.step_costs = {r.recording.evaluations, r.recording.screens, r.recording.planning_cpu_seconds,
                    r.recording.planning_seconds};
  out.convergence = std::move(r.recording.convergence);
  if (trajectories) out.recording = std::move(r.recording);
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.host = host_name();
  out.plugin = find_algorithm(v.algorithm).plugin;
  return out;
}

namespace {

// What the threads of run_experiment share: the counts, the lowest-numbered failed task
// and the first error storing a run, which ends the whole run.
class SharedRunState {
 public:
  SharedRunState(const ExperimentSpec& spec, Store& store, Progress& progress, bool trajectories)
      : spec_(spec), store_(store), progress_(progress), trajectories_(trajectories) {}

  bool store_failed() const { return store_failed_.load(); }
  std::size_t completed() const { return completed_.load(); }

  // A task that throws (a plugin's or a Python optimizer's exception, a world that cannot
  // be placed) is recorded as failed and the others go on.
  void run(std::size_t id) {
    const auto begun = std::chrono::steady_clock::now();
    std::optional<TaskResult> result;
    std::string what;
    try {
      result = run_task(spec_, id, trajectories_);
    } catch (const std::exception& e) {
      what = e.what();
    }
    try {
      if (result) {
        store_.save(*result);
        completed_.fetch_add(1);
      } else {
        store_.save_failure(id, what);
        note_failure(id, what);
      }
      // The task's time for the ETA includes storing it, a large part of a small task's.
      progress_.tick(id, std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count());
    } catch (const std::exception& e) {
      std::lock_guard lock(error_mutex_);
      if (!store_error_) {
        const std::string task = label(id);
        store_error_ = std::make_exception_ptr(
            Error(result ? fmt::format("{}: {}", task, e.what())
                         : fmt::format("{}: {} (and it could not be recorded: {})", task, what, e.what())));
      }
      store_failed_.store(true);
    }
  }

  // After every thread: the store's error, else the failed tasks', as an exception.
  void throw_errors() const {
    if (store_error_) std::rethrow_exception(store_error_);
    if (failures_.load() > 0) throw Error(failed_tasks_message(first_failure_, failures_.load()));
  }

 private:
  std::string label(std::size_t id) const {
    const Task t = spec_.task(id);
    return fmt::format("task {} ({}, {}, run {})", t.id, spec_.condition(t.condition).label,
                       spec_.variant(t.variant).label, t.run);
  }

  void note_failure(std::size_t id, const std::string& what) {
    failures_.fetch_add(1);
    std::lock_guard lock(error_mutex_);
    if (first_failure_.empty() || id < first_failure_id_) {
      first_failure_id_ = id;
      first_failure_ = fmt::format("{}: {}", label(id), what);
    }
  }

  const ExperimentSpec& spec_;
  Store& store_;
  Progress& progress_;
  const bool trajectories_;
  std::atomic<std::size_t> completed_{0};
  std::atomic<std::size_t> failures_{0};
  std::atomic<bool> store_failed_{false};
  std::mutex error_mutex_;
  std::string first_failure_;
  std::size_t first_failure_id_ = 0;
  std::exception_ptr store_error_;
};

}  // namespace

RunSummary run_experiment(const ExperimentSpec& spec, Store& store, const RunOptions& options,
                          const std::atomic<bool>& stop) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<bool> done = store.finished();
  RunSummary summary;
  summary.total = done.size();
  summary.stored_before = static_cast<std::size_t>(std::count(done.begin(), done.end(), true));

  const int threads = options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(std::max(1, threads)));
  Progress progress(spec.name, task_weights(spec), done, options.progress, options.progress_period);
  SharedRunState state(spec, store, progress, options.trajectories);
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, done.size(), 1),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t id = range.begin(); id != range.end(); ++id) {
          if (done[id]) continue;
          if (stop.load() || state.store_failed()) return;
          state.run(id);
        }
      },
      tbb::simple_partitioner());
  progress.finish();
  state.throw_errors();
  summary.completed = state.completed();
  summary.interrupted = summary.stored_before + summary.completed < summary.total;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace swarmbench
