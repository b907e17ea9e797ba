#include "experiments/runner.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>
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
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  std::exception_ptr first_error;
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, done.size(), 1),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t id = range.begin(); id != range.end(); ++id) {
          if (done[id]) continue;
          if (stop.load() || failed.load()) return;
          try {
            // The task's time for the ETA includes storing it, a large part of a small task's.
            const auto begun = std::chrono::steady_clock::now();
            store.save(run_task(spec, id, options.trajectories));
            completed.fetch_add(1);
            progress.tick(id, std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count());
          } catch (const std::exception& e) {
            const Task t = spec.task(id);
            const std::string what = e.what();
            std::string recorded;
            try {
              store.save_failure(id, what);
            } catch (const std::exception& s) {
              recorded = fmt::format(" (and it could not be recorded: {})", s.what());
            }
            std::lock_guard lock(error_mutex);
            if (!first_error) {
              first_error = std::make_exception_ptr(Error(fmt::format(
                  "task {} ({}, {}, run {}): {}{}", t.id, spec.condition(t.condition).label,
                  spec.variant(t.variant).label, t.run, what, recorded)));
            }
            failed.store(true);
          }
        }
      },
      tbb::simple_partitioner());
  progress.finish();
  if (first_error) std::rethrow_exception(first_error);
  summary.completed = completed.load();
  summary.interrupted = summary.stored_before + summary.completed < summary.total;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace swarmbench
