#include "experiments/task_codec.hpp"

#include <cstring>
#include <type_traits>

#include "core/error.hpp"

namespace swarmbench {
namespace {

constexpr std::uint32_t magic = 0x53425452;  // "SBTR"
constexpr std::uint32_t version = 1;

class Writer {
 public:
  template <typename T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void put_size(std::size_t n) { put(static_cast<std::uint64_t>(n)); }
  template <typename T>
  void put_vector(const std::vector<T>& v) {
    put_size(v.size());
    for (const T& x : v) put(x);
  }
  void put_points(const std::vector<Vec2>& v) {
    put_size(v.size());
    for (const Vec2& p : v) {
      put(p.x());
      put(p.y());
    }
  }
  void put_string(const std::string& s) {
    put_size(s.size());
    out_ += s;
  }
  void put_counts(const CollisionCounts& c) {
    put(c.box_blocked);
    put(c.box_swept);
    put(c.robot);
    put(c.wall);
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {}
  template <typename T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T v;
    std::memcpy(&v, in_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::size_t get_size(std::size_t element_bytes) {
    const auto n = get<std::uint64_t>();
    if (element_bytes > 0 && n > (in_.size() - at_) / element_bytes) fail();
    return static_cast<std::size_t>(n);
  }
  template <typename T>
  std::vector<T> get_vector() {
    std::vector<T> v(get_size(sizeof(T)));
    for (T& x : v) x = get<T>();
    return v;
  }
  std::vector<Vec2> get_points() {
    std::vector<Vec2> v(get_size(2 * sizeof(double)));
    for (Vec2& p : v) {
      const double x = get<double>();
      p = Vec2(x, get<double>());
    }
    return v;
  }
  std::string get_string() {
    const std::size_t n = get_size(1);
    std::string s = in_.substr(at_, n);
    at_ += n;
    return s;
  }
  CollisionCounts get_counts() {
    CollisionCounts c;
    c.box_blocked = get<int>();
    c.box_swept = get<int>();
    c.robot = get<int>();
    c.wall = get<int>();
    return c;
  }
  void finish() const {
    if (at_ != in_.size()) fail();
  }

 private:
  void need(std::size_t n) const {
    if (n > in_.size() - at_) fail();
  }
  [[noreturn]] static void fail() { throw Error("task result: truncated or malformed bytes"); }
  const std::string& in_;
  std::size_t at_ = 0;
};

}  // namespace

std::string encode_task_result(const TaskResult& r) {
  Writer w;
  w.put(magic);
  w.put(version);
  w.put_size(r.task.id);
  w.put_size(r.task.condition);
  w.put_size(r.task.variant);
  w.put(r.task.run);
  w.put(r.world_seed);
  w.put(r.optimizer_seed);
  const EpisodeMetrics& m = r.metrics;
  w.put(m.robots);
  w.put(m.steps);
  w.put(static_cast<std::uint8_t>(m.success ? 1 : 0));
  w.put(m.captured);
  w.put_vector(m.path_length);
  w.put_vector(m.ideal_path_length);
  w.put_vector(m.capture_step);
  w.put(m.tpd);
  w.put_vector(m.utd);
  w.put(m.autd);
  w.put_counts(m.collisions);
  w.put_size(m.robot_collisions.size());
  for (const CollisionCounts& c : m.robot_collisions) w.put_counts(c);
  w.put(m.min_clearance_obstacle);
  w.put(m.min_clearance_robot);
  w.put_size(m.evaluations);
  w.put_size(m.screens);
  w.put(m.planning_seconds);
  w.put(m.planning_cpu_seconds);
  w.put_vector(r.step_costs.evaluations);
  w.put_vector(r.step_costs.screens);
  w.put_vector(r.step_costs.cpu_seconds);
  w.put_vector(r.step_costs.seconds);
  w.put(r.wall_seconds);
  w.put_string(r.host);
  w.put(static_cast<std::uint8_t>(r.recording ? 1 : 0));
  if (r.recording) {
    w.put_size(r.recording->frames.size());
    for (const Frame& f : r.recording->frames) {
      w.put(f.t);
      w.put_points(f.robots);
      w.put_points(f.goals);
      w.put_points(f.boxes);
      w.put_vector(f.captured);
    }
  }
  return w.take();
}

TaskResult decode_task_result(const std::string& bytes) {
  Reader in(bytes);
  if (in.get<std::uint32_t>() != magic || in.get<std::uint32_t>() != version) {
    throw Error("task result: not an encoded result of this swarmbench version");
  }
  TaskResult r;
  r.task.id = in.get_size(0);
  r.task.condition = in.get_size(0);
  r.task.variant = in.get_size(0);
  r.task.run = in.get<int>();
  r.world_seed = in.get<std::uint64_t>();
  r.optimizer_seed = in.get<std::uint64_t>();
  EpisodeMetrics& m = r.metrics;
  m.robots = in.get<int>();
  m.steps = in.get<int>();
  m.success = in.get<std::uint8_t>() != 0;
  m.captured = in.get<int>();
  m.path_length = in.get_vector<double>();
  m.ideal_path_length = in.get_vector<double>();
  m.capture_step = in.get_vector<int>();
  m.tpd = in.get<double>();
  m.utd = in.get_vector<double>();
  m.autd = in.get<double>();
  m.collisions = in.get_counts();
  m.robot_collisions.resize(in.get_size(4 * sizeof(int)));
  for (CollisionCounts& c : m.robot_collisions) c = in.get_counts();
  m.min_clearance_obstacle = in.get<double>();
  m.min_clearance_robot = in.get<double>();
  m.evaluations = in.get_size(0);
  m.screens = in.get_size(0);
  m.planning_seconds = in.get<double>();
  m.planning_cpu_seconds = in.get<double>();
  r.step_costs.evaluations = in.get_vector<std::size_t>();
  r.step_costs.screens = in.get_vector<std::size_t>();
  r.step_costs.cpu_seconds = in.get_vector<double>();
  r.step_costs.seconds = in.get_vector<double>();
  r.wall_seconds = in.get<double>();
  r.host = in.get_string();
  if (in.get<std::uint8_t>() != 0) {
    Recording rec;
    rec.frames.resize(in.get_size(sizeof(int)));
    for (Frame& f : rec.frames) {
      f.t = in.get<int>();
      f.robots = in.get_points();
      f.goals = in.get_points();
      f.boxes = in.get_points();
      f.captured = in.get_vector<std::uint8_t>();
    }
    r.recording = std::move(rec);
  }
  in.finish();
  return r;
}

}  // namespace swarmbench
