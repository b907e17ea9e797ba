#pragma once
// Progress of a long run on stderr: on a terminal, a bar redrawn in place with
// done/total, rate and ETA; otherwise a plain line every `period` seconds and at the end.
// The ETA weighs tasks by their expected cost (task_weights), since a spec's tasks can
// differ in size by orders of magnitude (fig7's grow with n). tick() is thread-safe; the
// drawing runs on a thread of its own.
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

class Progress {
 public:
  // `weights`: every task's weight, by id; `stored`: the tasks finished before this run.
  Progress(std::string what, std::vector<double> weights, const std::vector<bool>& stored, bool enabled,
           double period = 10.0);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void tick(std::size_t id) {
    done_.fetch_add(1);
    done_weight_.fetch_add(weights_.at(id));
  }
  void finish();

 private:
  void loop();
  void draw(bool final);

  std::string what_;
  std::vector<double> weights_;
  std::size_t total_ = 0;
  std::size_t already_ = 0;
  double remaining_weight_ = 0.0;  // of the tasks not stored when the run began
  bool enabled_;
  bool terminal_;
  double period_;
  std::atomic<std::size_t> done_{0};
  std::atomic<double> done_weight_{0.0};
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

// The seconds left when `done` of `remaining` weight took `elapsed` seconds, at that
// rate; infinity before any weight is done.
double eta_seconds(double done, double remaining, double elapsed);

// Each task's expected cost, by id, for the progress ETA: robots^2 x budget per robot x
// horizon. A step spends B = budget x robots evaluations, each about as dear as the
// robots it moves; on fig7 the time per task grows about as n^2 (n = 5 to 25: x21).
std::vector<double> task_weights(const ExperimentSpec& spec);

// "1h02m", "3m05s", "12s"
std::string format_duration(double seconds);

}  // namespace swarmbench
