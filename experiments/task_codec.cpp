#include "experiments/task_codec.hpp"

#include <algorithm>
#include <cstring>
#include <type_traits>

#include "core/error.hpp"

namespace swarmbench {
namespace {

constexpr std::uint32_t magic = 0x53425452;  // "SBTR"
constexpr std::uint32_t version = 2;  // 2: the whole recording

// The fewest bytes an encoded T takes, to refuse lengths the bytes left cannot hold.
template <typename T>
constexpr std::size_t min_bytes() {
  if constexpr (std::is_same_v<T, Collision>) return 3 * sizeof(int) + 2;
  if constexpr (std::is_same_v<T, Decision>) return 3 * sizeof(std::uint64_t);  // three lengths
  return sizeof(T);
}

// One list of fields serves both directions: Writer and Reader each define field(T&)
// for numbers, vectors, points, strings, collision counts, collisions and decisions.
class Writer {
 public:
  template <typename T>
  void field(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <typename T>
  void field(const std::vector<T>& v) {
    field(static_cast<std::uint64_t>(v.size()));
    for (const T& x : v) field(x);
  }
  void field(const Vec2& p) {
    field(p.x());
    field(p.y());
  }
  void field(const std::string& s) {
    field(static_cast<std::uint64_t>(s.size()));
    out_ += s;
  }
  void field(const CollisionCounts& c) {
    field(c.box_blocked);
    field(c.box_swept);
    field(c.robot);
    field(c.wall);
  }
  void field(const Collision& c) {
    field(c.step);
    field(c.robot);
    field(c.other);
    field(static_cast<std::uint8_t>(c.kind));
    field(static_cast<std::uint8_t>(c.blocked ? 1 : 0));
  }
  void field(const Decision& d) {
    field(d.proposed);
    field(d.delta);
    field(d.heading);
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {}
  template <typename T>
  void field(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    std::memcpy(&v, in_.data() + at_, sizeof v);
    at_ += sizeof v;
  }
  template <typename T>
  void field(std::vector<T>& v) {
    v.resize(count(min_bytes<T>()));
    for (T& x : v) field(x);
  }
  void field(Vec2& p) {
    double x = 0.0;
    double y = 0.0;
    field(x);
    field(y);
    p = Vec2(x, y);
  }
  void field(std::string& s) {
    const std::size_t n = count(1);
    s = in_.substr(at_, n);
    at_ += n;
  }
  void field(CollisionCounts& c) {
    field(c.box_blocked);
    field(c.box_swept);
    field(c.robot);
    field(c.wall);
  }
  void field(Collision& c) {
    field(c.step);
    field(c.robot);
    field(c.other);
    std::uint8_t kind = 0;
    std::uint8_t blocked = 0;
    field(kind);
    field(blocked);
    c.kind = static_cast<CollisionKind>(kind);
    c.blocked = blocked != 0;
  }
  void field(Decision& d) {
    field(d.proposed);
    field(d.delta);
    field(d.heading);
  }
  void finish() const {
    if (at_ != in_.size()) fail();
  }

 private:
  // A length prefix, checked against the bytes left (each element at least `bytes`).
  std::size_t count(std::size_t bytes) {
    std::uint64_t n = 0;
    field(n);
    if (n > (in_.size() - at_) / std::max<std::size_t>(1, bytes)) fail();
    return static_cast<std::size_t>(n);
  }
  void need(std::size_t n) const {
    if (n > in_.size() - at_) fail();
  }
  [[noreturn]] static void fail() { throw Error("task result: truncated or malformed bytes"); }
  const std::string& in_;
  std::size_t at_ = 0;
};

// Every field, in order; `R` is TaskResult or const TaskResult.
template <typename Archive, typename R>
void fields(Archive& a, R& r) {
  a.field(r.task.id);
  a.field(r.task.condition);
  a.field(r.task.variant);
  a.field(r.task.run);
  a.field(r.world_seed);
  a.field(r.optimizer_seed);
  auto& m = r.metrics;
  a.field(m.robots);
  a.field(m.steps);
  a.field(m.success);
  a.field(m.captured);
  a.field(m.path_length);
  a.field(m.ideal_path_length);
  a.field(m.capture_step);
  a.field(m.tpd);
  a.field(m.utd);
  a.field(m.autd);
  a.field(m.collisions);
  a.field(m.robot_collisions);
  a.field(m.min_clearance_obstacle);
  a.field(m.min_clearance_robot);
  a.field(m.evaluations);
  a.field(m.screens);
  a.field(m.planning_seconds);
  a.field(m.planning_cpu_seconds);
  a.field(r.step_costs.evaluations);
  a.field(r.step_costs.screens);
  a.field(r.step_costs.cpu_seconds);
  a.field(r.step_costs.seconds);
  a.field(r.wall_seconds);
  a.field(r.host);
}

// Of a recording, what the store writes: each frame, the box sides, the decisions and
// the collisions (not the world's configuration, nor the per-step costs: step_costs).
template <typename Archive, typename F>
void frame_fields(Archive& a, F& f) {
  a.field(f.t);
  a.field(f.robots);
  a.field(f.goals);
  a.field(f.goal_velocities);
  a.field(f.boxes);
  a.field(f.box_velocities);
  a.field(f.captured);
}

template <typename Archive, typename R>
void recording_fields(Archive& a, R& rec) {
  a.field(rec.box_sides);
  a.field(rec.decisions);
  a.field(rec.collisions);
}

}  // namespace

std::string encode_task_result(const TaskResult& r) {
  Writer w;
  w.field(magic);
  w.field(version);
  fields(w, r);
  w.field(static_cast<std::uint8_t>(r.recording ? 1 : 0));
  if (r.recording) {
    w.field(static_cast<std::uint64_t>(r.recording->frames.size()));
    for (const Frame& f : r.recording->frames) frame_fields(w, f);
    recording_fields(w, *r.recording);
  }
  return w.take();
}

TaskResult decode_task_result(const std::string& bytes) {
  Reader in(bytes);
  std::uint32_t m = 0;
  std::uint32_t v = 0;
  in.field(m);
  in.field(v);
  if (m != magic || v != version) throw Error("task result: not an encoded result of this swarmbench version");
  TaskResult r;
  fields(in, r);
  std::uint8_t recorded = 0;
  in.field(recorded);
  if (recorded != 0) {
    Recording rec;
    std::vector<Frame>& frames = rec.frames;
    std::uint64_t n = 0;
    in.field(n);
    if (n > bytes.size()) throw Error("task result: truncated or malformed bytes");
    frames.resize(static_cast<std::size_t>(n));
    for (Frame& f : frames) frame_fields(in, f);
    recording_fields(in, rec);
    r.recording = std::move(rec);
  }
  in.finish();
  return r;
}

}  // namespace swarmbench
