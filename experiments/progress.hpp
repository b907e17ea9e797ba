#pragma once
// Progress of a long run on stderr: on a terminal, a bar redrawn in place with
// done/total, rate and ETA; otherwise a plain line every `period` seconds and at the end.
// tick() is thread-safe; the drawing runs on a thread of its own.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <string>
#include <thread>

namespace swarmbench {

class Progress {
 public:
  Progress(std::string what, std::size_t total, std::size_t already, bool enabled, double period = 10.0);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void tick() { done_.fetch_add(1); }
  void finish();

 private:
  void loop();
  void draw(bool final);

  std::string what_;
  std::size_t total_;
  std::size_t already_;
  bool enabled_;
  bool terminal_;
  double period_;
  std::atomic<std::size_t> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

// "1h02m", "3m05s", "12s"
std::string format_duration(double seconds);

}  // namespace swarmbench
