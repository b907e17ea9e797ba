#include "experiments/runner.hpp"

#include <algorithm>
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
  SimulateResult r = simulate(rq);
  TaskResult out;
  out.task = task;
  out.world_seed = r.provenance->world_seed;
  out.optimizer_seed = r.optimizer_seed;
  out.metrics = std::move(r.metrics);
  out.step_costs = {r.recording.evaluations, r.recording.screens, r.recording.planning_cpu_seconds,
                    r.recording.planning_seconds};
  if (trajectories) out.recording = std::move(r.recording);
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.host = host_name();
  out.plugin = find_algorithm(v.algorithm).plugin;
  return out;
}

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
  std::atomic<std::size_t> completed{0};
  std::atomic<std::size_t> failures{0};
  std::atomic<bool> store_failed{false};
  std::mutex error_mutex;
  std::string first_failure;        // the lowest-numbered failed task's line
  std::size_t first_failure_id = 0;
  std::exception_ptr store_error;   // a run that cannot be stored ends the whole run
  const auto label = [&](std::size_t id) {
    const Task t = spec.task(id);
    return fmt::format("task {} ({}, {}, run {})", t.id, spec.condition(t.condition).label,
                       spec.variant(t.variant).label, t.run);
  };
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, done.size(), 1),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t id = range.begin(); id != range.end(); ++id) {
          if (done[id]) continue;
          if (stop.load() || store_failed.load()) return;
          // A task that throws (a plugin's or a Python optimizer's exception, a world that
          // cannot be placed) is recorded as failed and the others go on.
          const auto begun = std::chrono::steady_clock::now();
          std::optional<TaskResult> result;
          std::string what;
          try {
            result = run_task(spec, id, options.trajectories);
          } catch (const std::exception& e) {
            what = e.what();
          }
          try {
            if (result) {
              store.save(*result);
              completed.fetch_add(1);
            } else {
              store.save_failure(id, what);
              failures.fetch_add(1);
              std::lock_guard lock(error_mutex);
              if (first_failure.empty() || id < first_failure_id) {
                first_failure_id = id;
                first_failure = fmt::format("{}: {}", label(id), what);
              }
            }
            // The task's time for the ETA includes storing it, a large part of a small task's.
            progress.tick(id, std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count());
          } catch (const std::exception& e) {
            std::lock_guard lock(error_mutex);
            if (!store_error) {
              const std::string task = label(id);
              store_error = std::make_exception_ptr(
                  Error(result ? fmt::format("{}: {}", task, e.what())
                               : fmt::format("{}: {} (and it could not be recorded: {})", task, what, e.what())));
            }
            store_failed.store(true);
          }
        }
      },
      tbb::simple_partitioner());
  progress.finish();
  if (store_error) std::rethrow_exception(store_error);
  if (failures.load() > 0) throw Error(failed_tasks_message(first_failure, failures.load()));
  summary.completed = completed.load();
  summary.interrupted = summary.stored_before + summary.completed < summary.total;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace swarmbench
