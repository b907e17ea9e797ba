#include "experiments/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

namespace swarmbench {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto s = static_cast<long>(std::lround(seconds));
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

std::vector<double> task_weights(const ExperimentSpec& spec) {
  std::vector<double> per_condition(spec.condition_count());
  for (std::size_t c = 0; c < per_condition.size(); ++c) {
    const Condition k = spec.condition(c);
    const double n = k.scenario.robots;
    per_condition[c] = n * n * k.episode.problem.budget_per_robot * k.scenario.world.horizon;
  }
  std::vector<double> out(spec.task_count());
  for (std::size_t id = 0; id < out.size(); ++id) out[id] = per_condition[spec.task(id).condition];
  return out;
}

namespace {

// How per-task seconds grow with weight among the classes done: the least-squares slope
// of log seconds on log weight, 1 (the weights' own guess) with fewer than two classes,
// kept in [0, 2] so that two noisy classes cannot run away.
double weight_exponent(const std::vector<SizeClass>& classes) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const SizeClass& c : classes) {
    if (c.done == 0 || !(c.seconds > 0.0) || !(c.weight > 0.0)) continue;
    const double x = std::log(c.weight);
    const double y = std::log(c.seconds / static_cast<double>(c.done));
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double spread = n * sxx - sx * sx;
  if (n < 2 || !(spread > 1e-12)) return 1.0;
  return std::clamp((n * sxy - sx * sy) / spread, 0.0, 2.0);
}

}  // namespace

double eta_seconds(const std::vector<SizeClass>& classes, double elapsed) {
  double spent = 0.0;
  for (const SizeClass& c : classes) spent += c.seconds;
  if (!(spent > 0.0) || !(elapsed > 0.0)) return INFINITY;
  const double exponent = weight_exponent(classes);
  double left = 0.0;
  for (const SizeClass& c : classes) {
    if (c.remaining == 0) continue;
    double per_task = c.done > 0 ? c.seconds / static_cast<double>(c.done) : NAN;
    if (c.done == 0) {
      double nearest = INFINITY;
      for (const SizeClass& d : classes) {
        const double distance = std::abs(std::log(c.weight / d.weight));
        if (d.done > 0 && d.seconds > 0.0 && distance < nearest) {
          nearest = distance;
          per_task = d.seconds / static_cast<double>(d.done) * std::pow(c.weight / d.weight, exponent);
        }
      }
      if (!std::isfinite(per_task)) return INFINITY;
    }
    left += per_task * static_cast<double>(c.remaining);
  }
  return left * elapsed / spent;
}

Progress::Progress(std::string what, std::vector<double> weights, const std::vector<bool>& stored, bool enabled,
                   double period)
    : what_(std::move(what)),
      class_of_(weights.size()),
      total_(weights.size()),
      enabled_(enabled),
      terminal_(isatty(STDERR_FILENO) == 1),
      period_(terminal_ ? 0.25 : period),
      start_(std::chrono::steady_clock::now()) {
  if (stored.size() != weights.size()) throw std::logic_error("Progress: a weight per task and a stored flag per task");
  std::map<double, std::size_t> index;  // weight -> class
  for (std::size_t id = 0; id < total_; ++id) {
    const auto [it, added] = index.try_emplace(weights[id], classes_.size());
    if (added) classes_.push_back({weights[id], 0, 0, 0.0});
    class_of_[id] = it->second;
    if (stored[id]) {
      ++already_;
    } else {
      ++classes_[it->second].remaining;
    }
  }
  enabled_ = enabled_ && total_ > already_;
  if (enabled_) thread_ = std::thread([this] { loop(); });
}

void Progress::tick(std::size_t id, double seconds) {
  done_.fetch_add(1);
  std::lock_guard lock(classes_mutex_);
  SizeClass& c = classes_.at(class_of_.at(id));
  if (c.remaining > 0) --c.remaining;
  ++c.done;
  c.seconds += std::max(0.0, seconds);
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
  if (enabled_ && !broken_.load()) safe_draw(true);
}

void Progress::loop() {
  std::unique_lock lock(mutex_);
  while (!wake_.wait_for(lock, std::chrono::duration<double>(period_), [this] { return stopping_; })) {
    lock.unlock();
    safe_draw(false);
    lock.lock();
    if (broken_.load()) return;  // stderr failed: no more lines, the run goes on
  }
}

// Progress is a courtesy: nothing it does may end the run or change its exit code, so
// any failure (stderr full or closed, an exception) only stops further lines.
void Progress::safe_draw(bool final) noexcept {
  try {
    if (!write_line(draw(final))) broken_.store(true);
  } catch (...) {
    broken_.store(true);
  }
}

bool Progress::write_line(const std::string& line) noexcept {
  std::clearerr(stderr);
  const bool written = std::fwrite(line.data(), 1, line.size(), stderr) == line.size();
  return std::fflush(stderr) == 0 && written && std::ferror(stderr) == 0;
}

std::string Progress::draw(bool final) {
  const std::size_t now = done_.load();
  const std::size_t stored = already_ + now;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(now) / elapsed : 0.0;
  double eta = INFINITY;
  {
    std::lock_guard lock(classes_mutex_);
    eta = eta_seconds(classes_, elapsed);
  }
  const std::string numbers = fmt::format("{}/{} runs, {:.2f} runs/s, {} {}", stored, total_, rate,
                                          final ? "took" : "ETA", final ? format_duration(elapsed) : format_duration(eta));
  if (terminal_) {
    constexpr int width = 30;
    const int filled = total_ > 0 ? static_cast<int>(width * stored / total_) : width;
    return fmt::format("\r{} [{}{}] {}\x1b[K{}", what_, std::string(static_cast<std::size_t>(filled), '#'),
                       std::string(static_cast<std::size_t>(width - filled), '.'), numbers, final ? "\n" : "");
  }
  return fmt::format("{}: {}\n", what_, numbers);
}

}  // namespace swarmbench
