#include "experiments/spec.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "algorithms/plugin_loader.hpp"
#include "core/error.hpp"
#include "core/random.hpp"
#include "experiments/shipped_specs.hpp"
#include "experiments/spec_canonical.hpp"
#include "experiments/spec_conditions.hpp"
#include "experiments/spec_expansion.hpp"
#include "experiments/spec_toml.hpp"
#include "experiments/spec_variants.hpp"
#include "scenarios/toml_text.hpp"

// The spec as a whole: its top-level keys, the assembly of conditions, variants and the
// canonical form (each in its own spec_*.cpp), and the ExperimentSpec decoded from them.
namespace swarmbench {

using spec_detail::SpecReader;

std::size_t ExperimentSpec::condition_count() const { return expansion->conditions.size(); }
std::size_t ExperimentSpec::variant_count() const { return expansion->variants; }

Condition ExperimentSpec::condition(std::size_t i) const {
  if (i >= condition_count()) throw std::out_of_range(fmt::format("spec: no condition {}", i));
  return spec_detail::make_condition(expansion->conditions.point(i), true);
}

AlgorithmVariant ExperimentSpec::variant(std::size_t i) const {
  if (i >= variant_count()) throw std::out_of_range(fmt::format("spec: no variant {}", i));
  const spec_detail::VariantBlock& b = expansion->block_of(i);
  return spec_detail::make_variant(b.algorithm, b.grid.point(i - b.first));
}

const std::string& ExperimentSpec::variant_algorithm(std::size_t i) const {
  if (i >= variant_count()) throw std::out_of_range(fmt::format("spec: no variant {}", i));
  return expansion->block_of(i).algorithm;
}

Task ExperimentSpec::task(std::size_t id) const {
  if (id >= task_count()) throw std::out_of_range(fmt::format("spec: no task {}", id));
  const std::size_t v = variant_count();
  const auto r = static_cast<std::size_t>(runs);
  Task t;
  t.id = id;
  t.variant = id % v;
  t.run = static_cast<int>((id / v) % r) + 1;
  t.condition = id / (v * r);
  return t;
}

namespace {

// `plugins = ["path.so", ...]`: the paths as written; with a base folder, each is loaded
// (relative to it) before the algorithms are read.
std::vector<std::string> read_plugins(const SpecReader& in, const toml::table& root, const std::filesystem::path* base) {
  std::vector<std::string> out;
  const toml::node* n = root.get("plugins");
  if (n == nullptr) return out;
  const toml::array* list = n->as_array();
  if (list == nullptr) in.fail(*n, "plugins", "expected an array of plugin paths (shared libraries)");
  for (std::size_t i = 0; i < list->size(); ++i) {
    const toml::node& item = *list->get(i);
    const auto path = item.value<std::string>();
    const std::string field = fmt::format("plugins[{}]", i);
    if (!path) in.wrong_type(item, field, "a string, a plugin's path (a shared library)");
    if (path->empty()) in.fail(item, field, "expected a plugin's path (a shared library)");
    out.push_back(*path);
    if (base == nullptr) continue;
    const std::filesystem::path p(*path);
    const std::filesystem::path file = p.is_absolute() || base->empty() ? p : *base / p;
    std::error_code error;
    if (!std::filesystem::exists(file, error) && !loaded_plugins().empty()) {
      // The plugins given with --plugin stand in for a spec's that is not where it says.
      fmt::print(stderr, "spec {}: {}: {} not found; using the plugins given with --plugin\n", in.source(), field,
                 file.string());
      continue;
    }
    try {
      load_plugin(file.string());
    } catch (const Error& e) {
      // The loader names the command line's --plugin; here the field is the spec's.
      in.fail(item.source(), e.field() == "--plugin" ? e.with_field(field) : e.at(field));
    }
  }
  return out;
}

// A spec's name is also its default database's file name, results/<name>.db.
void check_name(const SpecReader& in, const toml::table& root, const std::string& name) {
  const auto ok_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'; };
  if (name.empty() || name.size() > 100 || !std::isalnum(static_cast<unsigned char>(name.front())) ||
      !std::all_of(name.begin(), name.end(), ok_char)) {
    in.fail(*root.get("name"), "name",
            fmt::format("'{}' is not allowed; allowed 1 to 100 letters, digits, '.', '_' or '-', starting with a letter "
                        "or digit (it names results/<name>.db)",
                        name));
  }
}

// The keys of the spec itself: name, description, table, runs, master_seed, numerics.
void read_top_keys(const SpecReader& in, const toml::table& root, ExperimentSpec& spec) {
  const toml::node* nn = root.get("name");
  if (nn == nullptr) in.fail(root.source(), "name", "missing; every spec has a name");
  if (!nn->is_string()) in.wrong_type(*nn, "name", "a string (it names results/<name>.db)");
  const std::string name = nn->value_or(std::string{});
  check_name(in, root, name);
  spec.name = name;
  if (const toml::node* d = root.get("description")) {
    if (!d->is_string()) in.wrong_type(*d, "description", "a string");
    spec.description = d->value_or(std::string{});
  }
  if (const toml::node* t = root.get("table")) {
    const auto view = t->value<std::string>();
    if (!view) in.wrong_type(*t, "table", "a string, \"conditions\" or \"pooled\"");
    if (*view != "conditions" && *view != "pooled") {
      in.fail(*t, "table", "not allowed; allowed \"conditions\" (one block per condition) or \"pooled\" (over problems)");
    }
    spec.pooled_table = *view == "pooled";
  }
  if (const toml::node* r = root.get("runs")) {
    if (!r->is_integer()) in.wrong_type(*r, "runs", "an integer in [1, 100000]");
    const auto runs = r->value<std::int64_t>();
    if (!runs || *runs < 1 || *runs > 100000) in.fail(*r, "runs", "out of range; allowed [1, 100000], integer");
    spec.runs = static_cast<int>(*runs);
  }
  if (const toml::node* s = root.get("master_seed")) {
    if (!s->is_integer()) in.wrong_type(*s, "master_seed", "an integer in [0, 9223372036854775807]");
    const auto seed = s->value<std::int64_t>();
    if (!seed || *seed < 0) in.fail(*s, "master_seed", "out of range; allowed [0, 9223372036854775807], integer");
    spec.master_seed = static_cast<std::uint64_t>(*seed);
  }
  if (const toml::node* n = root.get("numerics")) {
    const auto version = n->value<std::int64_t>();
    const std::string range = fmt::format("[{}, {}]", numerics_min, numerics_max);
    if (!n->is_integer()) in.wrong_type(*n, "numerics", "an integer in " + range);
    if (!version || *version < numerics_min || *version > numerics_max) {
      in.fail(*n, "numerics",
              "out of range; allowed " + range + ", integer (1: libm and Box-Muller; 2: SLEEF and ziggurat)");
    }
    spec.numerics = static_cast<Numerics>(*version);
    spec.numerics_given = true;
  }
}

// [record]: what each run keeps beyond its metrics.
void read_record(const SpecReader& in, const toml::table& root, ExperimentSpec& spec) {
  const toml::node* r = root.get("record");
  if (r == nullptr) return;
  if (!r->is_table()) in.wrong_type(*r, "record", "a table");
  if (const toml::node* c = r->as_table()->get("convergence_every")) {
    const auto every = c->value<std::int64_t>();
    if (!c->is_integer()) in.wrong_type(*c, "record.convergence_every", "an integer in [0, 100000]");
    if (!every || *every < 0 || *every > 100000) {
      in.fail(*c, "record.convergence_every", "out of range; allowed [0, 100000], integer (0: off)");
    }
    spec.convergence_every = static_cast<int>(*every);
  }
}

// The canonical form and the hash that covers it, from everything else the spec holds.
void seal(ExperimentSpec& spec) {
  spec.canonical = spec_detail::spec_canonical(spec, *spec.expansion);
  spec.hash = fmt::format("{:016x}", hash_name(spec.canonical));
}

}  // namespace

ExperimentSpec parse_spec(const std::string& text, const std::string& source, std::size_t max_tasks,
                          const std::filesystem::path* plugin_base) {
  const toml::table root = parse_toml(text, "spec", source);
  const SpecReader in(source, max_tasks);
  spec_detail::refuse_unknown_keys(in, root);
  ExperimentSpec spec;
  spec.source = source;
  spec.text = text;
  spec.plugins = read_plugins(in, root, plugin_base);
  read_top_keys(in, root, spec);
  read_record(in, root, spec);
  auto e = std::make_shared<SpecExpansion>();
  spec_detail::read_conditions(in, root, *e);
  e->blocks = spec_detail::read_variants(in, root, e->min_budget, e->conditions.size(), spec.plugins);
  e->variants = e->blocks.back().first + e->blocks.back().grid.size();
  spec.expansion = e;
  if (spec.task_count() > max_tasks) {
    in.fail(root.source(), "spec", fmt::format("{} tasks (conditions x variants x runs); at most {}", spec.task_count(),
                                               max_tasks));
  }
  seal(spec);
  return spec;
}

ExperimentSpec at_numerics(ExperimentSpec spec, Numerics n) {
  spec.numerics = n;
  seal(spec);
  return spec;
}

ExperimentSpec load_spec(const std::string& path) {
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  return parse_spec(read_text_file(path, "spec"), path, default_max_tasks, &base);
}

std::vector<std::string> shipped_spec_names() {
  std::vector<std::string> names;
  for (const auto& s : shipped_specs()) names.emplace_back(s.name);
  return names;
}

ExperimentSpec shipped_spec(const std::string& name) {
  for (const auto& s : shipped_specs()) {
    if (s.name == name) return parse_spec(std::string(s.text), fmt::format("experiments/specs/{}.toml", name));
  }
  std::string known;
  for (const auto& n : shipped_spec_names()) known += (known.empty() ? "" : ", ") + n;
  throw Error(fmt::format("reproduce: unknown spec '{}'; did you mean '{}'? shipped: {}", name,
                          closest_name(name, shipped_spec_names()), known));
}

}  // namespace swarmbench
