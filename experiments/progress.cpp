#include "experiments/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include <fmt/format.h>

namespace swarmbench {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto s = static_cast<long>(std::lround(seconds));
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

Progress::Progress(std::string what, std::size_t total, std::size_t already, bool enabled, double period)
    : what_(std::move(what)),
      total_(total),
      already_(already),
      enabled_(enabled && total > already),
      terminal_(isatty(STDERR_FILENO) == 1),
      period_(terminal_ ? 0.25 : period),
      start_(std::chrono::steady_clock::now()) {
  if (enabled_) thread_ = std::thread([this] { loop(); });
}

Progress::~Progress() { finish(); }

void Progress::finish() {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (enabled_) draw(true);
}

void Progress::loop() {
  std::unique_lock lock(mutex_);
  while (!wake_.wait_for(lock, std::chrono::duration<double>(period_), [this] { return stopping_; })) {
    lock.unlock();
    draw(false);
    lock.lock();
  }
}

void Progress::draw(bool final) {
  const std::size_t now = done_.load();
  const std::size_t stored = already_ + now;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(now) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - stored) / rate : INFINITY;
  const std::string numbers = fmt::format("{}/{} runs, {:.2f} runs/s, {} {}", stored, total_, rate,
                                          final ? "took" : "ETA", final ? format_duration(elapsed) : format_duration(eta));
  if (terminal_) {
    constexpr int width = 30;
    const int filled = total_ > 0 ? static_cast<int>(width * stored / total_) : width;
    fmt::print(stderr, "\r{} [{}{}] {}\x1b[K{}", what_, std::string(static_cast<std::size_t>(filled), '#'),
               std::string(static_cast<std::size_t>(width - filled), '.'), numbers, final ? "\n" : "");
  } else {
    fmt::print(stderr, "{}: {}\n", what_, numbers);
  }
  std::fflush(stderr);
}

}  // namespace swarmbench
