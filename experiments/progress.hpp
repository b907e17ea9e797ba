#pragma once
// Progress of a long run on stderr: on a terminal, a bar redrawn in place with
// done/total, rate and ETA; otherwise a plain line every `period` seconds and at the end.
// Tasks differ in cost by orders of magnitude (fig7's grow with n), so the ETA counts
// time, not tasks: each finished task's seconds, per size class (tasks of one weight,
// task_weights), extrapolated to the classes not seen yet (eta_seconds). tick() is thread-safe; the drawing runs on a thread
// of its own. Nothing here throws out of that thread or out of finish(): a failed write
// to stderr (2>/dev/full) only stops the lines, never the run.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "experiments/spec.hpp"

namespace swarmbench {

// The tasks of one weight: how many are left, and the seconds of those done.
struct SizeClass {
  double weight = 0.0;
  std::size_t remaining = 0;
  std::size_t done = 0;
  double seconds = 0.0;  // of the done ones, each on its own clock
};
// The wall seconds left after `elapsed`: every remaining task's expected seconds, at
// the rate task seconds accrued so far (about the threads at work). A task's expected
// seconds are its class's mean; for a class not done yet, the mean of the nearest class
// done (by log weight) scaled by (weight ratio)^b, b fitted on the classes done (log
// seconds on log weight; 1 with fewer than two, at most 2). Infinity before any is done.
double eta_seconds(const std::vector<SizeClass>& classes, double elapsed);

class Progress {
 public:
  // `weights`: every task's weight, by id; `stored`: the tasks finished before this run.
  Progress(std::string what, std::vector<double> weights, const std::vector<bool>& stored, bool enabled,
           double period = 10.0);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Task `id` finished after `seconds` of its own (wall clock).
  void tick(std::size_t id, double seconds);
  void finish();

 private:
  void loop();
  void safe_draw(bool final) noexcept;
  std::string draw(bool final);  // the line, not yet written
  static bool write_line(const std::string& line) noexcept;

  std::string what_;
  std::vector<std::size_t> class_of_;  // by task id
  std::vector<SizeClass> classes_;     // guarded by classes_mutex_
  std::mutex classes_mutex_;
  std::size_t total_ = 0;
  std::size_t already_ = 0;
  bool enabled_;
  bool terminal_;
  double period_;
  std::atomic<std::size_t> done_{0};
  std::atomic<bool> broken_{false};  // a write to stderr failed: no more lines
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

// Each task's expected cost, by id, for the progress ETA: robots^2 x budget per robot x
// horizon. A step spends B = budget x robots evaluations, each about as dear as the
// robots it moves. Only a prior: on fig7 a task of n = 25 took 14 to 39 times one of
// n = 5 (25 by the weights), so the ETA uses measured seconds and their fitted growth.
std::vector<double> task_weights(const ExperimentSpec& spec);

// "1h02m", "3m05s", "12s"
std::string format_duration(double seconds);

}  // namespace swarmbench
