#include "scenarios/scenario_file.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "scenarios/generator.hpp"
#include "scenarios/toml_text.hpp"

namespace swarmbench {
namespace {

constexpr const char* format_name = "swarmbench-scenario";
constexpr int format_version = 1;

// Shortest round-trip text, always with a '.' or exponent so TOML reads a float.
std::string real(double x) {
  std::string s = fmt::format("{}", x);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string pair(const Vec2& v) { return fmt::format("[{}, {}]", real(v.x()), real(v.y())); }

// A scenario file's values, each refused as "scenario <source>: <field>: <problem>".
class ScenarioReader : public TomlReader {
 public:
  explicit ScenarioReader(std::string source) : TomlReader("scenario", std::move(source)) {}

  const toml::table& table(const toml::table& parent, const std::string& key,
                           const std::string& field) const {
    const toml::node* n = parent.get(key);
    if (n == nullptr) fail(field, "missing table");
    const toml::table* t = n->as_table();
    if (t == nullptr) fail(field, "expected a table, found " + toml_type_name(*n));
    return *t;
  }

  double number(const toml::table& t, const std::string& key, const std::string& field) const {
    const toml::node* n = t.get(key);
    if (n == nullptr) fail(field, "missing");
    if (const auto* f = n->as_floating_point()) return f->get();
    if (const auto* i = n->as_integer()) return static_cast<double>(i->get());
    fail(field, "expected a number, found " + toml_type_name(*n));
  }

  std::int64_t integer(const toml::table& t, const std::string& key, const std::string& field) const {
    const toml::node* n = t.get(key);
    if (n == nullptr) fail(field, "missing");
    if (const auto* i = n->as_integer()) return i->get();
    fail(field, "expected an integer, found " + toml_type_name(*n));
  }

  Vec2 point(const toml::table& t, const std::string& key, const std::string& field) const {
    const toml::array* a = t[key].as_array();
    if (a == nullptr || a->size() != 2) fail(field, "expected an array of 2 numbers");
    Vec2 v;
    for (std::size_t k = 0; k < 2; ++k) {
      const toml::node& n = *a->get(k);
      if (const auto* f = n.as_floating_point()) {
        v[static_cast<Eigen::Index>(k)] = f->get();
      } else if (const auto* i = n.as_integer()) {
        v[static_cast<Eigen::Index>(k)] = static_cast<double>(i->get());
      } else {
        fail(field, "expected an array of 2 numbers");
      }
    }
    return v;
  }

  const toml::array& tables(const toml::table& t, const std::string& key, std::int64_t expected,
                            const std::string& count_field) const {
    static const toml::array empty;
    const toml::array* a = &empty;
    if (const toml::node* n = t.get(key)) {
      a = n->as_array();
      if (a == nullptr || (!a->empty() && !a->is_array_of_tables())) {
        fail(key, "expected an array of tables [[" + key + "]]");
      }
    }
    if (static_cast<std::int64_t>(a->size()) != expected) {
      fail(key, fmt::format("{} entries but {} = {} (truncated file?)", a->size(), count_field,
                            expected));
    }
    return *a;
  }
};

const std::vector<std::string> top_keys{"format", "version", "provenance", "world", "robots", "boxes"};
// [world]: the counts, then every WorldConfig setting.
std::vector<std::string> world_keys() {
  std::vector<std::string> keys{"robots", "obstacles"};
  for (const auto& setting : world_settings()) keys.emplace_back(setting.key);
  return keys;
}
const std::vector<std::string> robot_keys{"start", "goal", "goal_velocity"};
const std::vector<std::string> box_keys{"center", "side", "velocity"};

// Every unknown key of the file, refused together before anything else is read.
void refuse_unknown_keys(const ScenarioReader& in, const toml::table& root) {
  const std::vector<std::string> world = world_keys();
  std::vector<std::string> schema = top_keys;
  for (const auto& k : world) schema.push_back("world." + k);
  for (const auto& k : robot_keys) schema.push_back("robots[]." + k);
  for (const auto& k : box_keys) schema.push_back("boxes[]." + k);
  UnknownKeys unknown = in.unknown_keys(schema);
  unknown.check(root, top_keys, "");
  if (const toml::table* w = root["world"].as_table()) unknown.check(*w, world, "world.");
  for (const auto& [key, allowed] : {std::pair{"robots", &robot_keys}, std::pair{"boxes", &box_keys}}) {
    const toml::array* list = root[key].as_array();
    if (list == nullptr) continue;
    for (std::size_t i = 0; i < list->size(); ++i) {
      if (const toml::table* t = list->get(i)->as_table()) unknown.check(*t, *allowed, fmt::format("{}[{}].", key, i));
    }
  }
  unknown.throw_if_any();
}

// An integer of the file within `range` (before it is narrowed to an int).
std::int64_t in_range(const ScenarioReader& in, std::int64_t v, const SettingRange& range, const std::string& field) {
  if (v < range.lo || v > range.hi) in.fail(field, fmt::format("out of range; allowed [{}, {}]", range.lo, range.hi));
  return v;
}

}  // namespace

std::string scenario_to_toml(const World& world, const std::optional<ScenarioProvenance>& from) {
  const WorldConfig& c = world.config();
  const WorldState& s = world.state();
  std::ostringstream out;
  out << "# swarmbench scenario: one world at t = 0 (docs/scenario-format.md)\n";
  out << fmt::format("format = \"{}\"\nversion = {}\n", format_name, format_version);
  if (from) {
    out << fmt::format(
        "\n[provenance]  # how the world was generated; not needed to replay it\n"
        "problem = {}\nrun = {}\nmaster_seed = \"{}\"\nworld_seed = \"{}\"\n",
        from->problem, from->run, from->master_seed, from->world_seed);
  }
  out << fmt::format("\n[world]\nrobots = {}\nobstacles = {}\n", s.robots.size(), s.boxes.size());
  for (const auto& setting : world_settings()) {
    const double v = setting.get(c);
    out << fmt::format("{} = {}\n", setting.key, setting.integer() ? fmt::format("{}", v) : real(v));
  }
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    out << fmt::format("\n[[robots]]\nstart = {}\ngoal = {}\ngoal_velocity = {}\n",
                       pair(s.robots[i]), pair(s.goals[i].position), pair(s.goals[i].velocity));
  }
  for (const MovingBox& b : s.boxes) {
    out << fmt::format("\n[[boxes]]\ncenter = {}\nside = {}\nvelocity = {}\n", pair(b.center),
                       real(b.side), pair(b.velocity));
  }
  return out.str();
}

void save_scenario(const World& world, const std::optional<ScenarioProvenance>& from,
                   const std::filesystem::path& path) {
  AtomicFile file(path, "--save-scenario");
  file.stream() << scenario_to_toml(world, from);
  file.commit();
}

World scenario_from_toml(const std::string& text, const std::string& source_name) {
  const toml::table root = parse_toml(text, "scenario", source_name);
  const ScenarioReader in(source_name);
  refuse_unknown_keys(in, root);
  if (root["format"].value<std::string>() != format_name) {
    in.fail("format", fmt::format("expected \"{}\"", format_name));
  }
  if (in.integer(root, "version", "version") != format_version) {
    in.fail("version", fmt::format("unsupported; this build reads version {}", format_version));
  }
  const toml::table& w = in.table(root, "world", "world");
  WorldConfig config;
  for (const auto& setting : world_settings()) {
    const std::string key(setting.key);
    const std::string field = "world." + key;
    setting.set(config, setting.integer()
                            ? static_cast<double>(in_range(in, in.integer(w, key, field), setting.range(config), field))
                            : in.number(w, key, field));
  }
  // The counts' ranges are the generator's (they depend on no other setting).
  auto count = [&](const char* key) {
    const std::string field = fmt::format("world.{}", key);
    return in_range(in, in.integer(w, key, field), find_setting(scenario_settings(), key)->range({}), field);
  };
  const auto n = count("robots");
  const auto m = count("obstacles");

  WorldState s;
  const toml::array& robots = in.tables(root, "robots", n, "world.robots");
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const toml::table& t = *robots.get(i)->as_table();
    const std::string f = fmt::format("robots[{}]", i);
    s.robots.push_back(in.point(t, "start", f + ".start"));
    s.goals.push_back({in.point(t, "goal", f + ".goal"),
                       in.point(t, "goal_velocity", f + ".goal_velocity")});
  }
  const toml::array& boxes = in.tables(root, "boxes", m, "world.obstacles");
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const toml::table& t = *boxes.get(b)->as_table();
    const std::string f = fmt::format("boxes[{}]", b);
    s.boxes.push_back({in.point(t, "center", f + ".center"), in.number(t, "side", f + ".side"),
                       in.point(t, "velocity", f + ".velocity")});
  }
  s.captured.assign(s.robots.size(), 0);
  try {
    return World(config, std::move(s));
  } catch (const Error& e) {
    throw e.at("scenario " + source_name);
  }
}

World load_scenario(const std::filesystem::path& path) {
  return scenario_from_toml(read_text_file(path.string(), "--scenario"), path.string());
}

}  // namespace swarmbench
