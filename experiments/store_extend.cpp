#include "experiments/store_extend.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <sstream>
#include <unordered_map>

#include <fmt/format.h>

#include "algorithms/registry.hpp"
#include "core/error.hpp"
#include "experiments/store_rows.hpp"

namespace swarmbench {
namespace {

constexpr std::size_t unpaired = static_cast<std::size_t>(-1);

// The line of a canonical form that starts with `prefix`, or "".
std::string canonical_line(const std::string& canonical, const std::string& prefix) {
  std::string line;
  for (std::istringstream lines(canonical); std::getline(lines, line);) {
    if (line.rfind(prefix, 0) == 0) return line;
  }
  return "";
}

// A condition's settings: the words of its canonical text ("robots=4", ...).
std::vector<std::string> settings_of(const std::string& canonical) {
  std::vector<std::string> out;
  std::string word;
  for (std::istringstream words(canonical); words >> word;) {
    if (word != "|") out.push_back(word);
  }
  return out;
}

// Pairs each stored item with the spec's item of the same identity, the k-th stored of
// an identity with the spec's k-th: equal identities run identical tasks, so any pairing
// would do, and this one keeps their order. Stored items are held by the hashes of their
// identities (a sweep may store millions of conditions), each match confirmed against
// `stored(i)`. Unpaired stored items keep `unpaired`.
std::vector<std::size_t> pair_by_identity(const std::vector<std::size_t>& stored_hashes,
                                          const std::function<std::string(std::size_t)>& stored, std::size_t count,
                                          const std::function<std::string(std::size_t)>& identity) {
  std::unordered_map<std::size_t, std::vector<std::size_t>> waiting;  // the first to pair last
  for (std::size_t i = stored_hashes.size(); i-- > 0;) waiting[stored_hashes[i]].push_back(i);
  std::vector<std::size_t> to(stored_hashes.size(), unpaired);
  std::size_t left = stored_hashes.size();
  for (std::size_t i = 0; i < count && left > 0; ++i) {
    const std::string text = identity(i);
    const auto it = waiting.find(std::hash<std::string>{}(text));
    if (it == waiting.end()) continue;
    std::vector<std::size_t>& candidates = it->second;
    for (std::size_t k = candidates.size(); k-- > 0;) {
      if (stored(candidates[k]) != text) continue;
      to[candidates[k]] = i;
      candidates.erase(candidates.begin() + static_cast<std::ptrdiff_t>(k));
      --left;
      break;
    }
  }
  return to;
}

std::string variant_identity(const std::string& algorithm, const ParamValues& resolved) {
  return algorithm + " " + store_rows::params_json(resolved);
}

std::string spaced(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

// Why a stored condition is not the spec's: the settings of it that no condition has.
std::string gone_condition(const ExperimentSpec& spec, const std::string& label, const std::string& canonical) {
  const std::vector<std::string> settings = settings_of(canonical);
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t k = 0; k < settings.size(); ++k) index.emplace(settings[k], k);
  std::vector<bool> seen(settings.size(), false);
  for (std::size_t i = 0; i < spec.condition_count(); ++i) {
    for (const std::string& s : settings_of(spec.condition(i).canonical)) {
      if (const auto it = index.find(s); it != index.end()) seen[it->second] = true;
    }
  }
  std::vector<std::string> missing;
  for (std::size_t k = 0; k < settings.size(); ++k) {
    if (!seen[k]) missing.push_back(settings[k]);
  }
  if (missing.empty()) return fmt::format("its condition '{}' is gone (this spec has its settings, never together)", label);
  return fmt::format("its condition '{}' is gone: no condition of this spec has {}", label, spaced(missing));
}

// Why a stored variant is not the spec's: its algorithm is gone, or the parameter
// values of it that no variant of its algorithm has.
std::string gone_variant(const ExperimentSpec& spec, const std::string& algorithm, const std::string& label,
                         const ParamValues& params) {
  bool algorithm_seen = false;
  std::map<std::string, bool> seen;
  for (const auto& [name, value] : params) seen[name] = false;
  for (std::size_t v = 0; v < spec.variant_count(); ++v) {
    if (spec.variant_algorithm(v) != algorithm) continue;
    algorithm_seen = true;
    const ParamValues resolved = resolved_params(algorithm, spec.variant(v).params);
    for (const auto& [name, value] : params) {
      const auto it = resolved.find(name);
      seen[name] = seen[name] || (it != resolved.end() && it->second == value);
    }
  }
  if (!algorithm_seen) return fmt::format("its algorithm '{}' is gone", algorithm);
  std::vector<std::string> missing;
  for (const auto& [name, value] : params) {
    if (!seen[name]) missing.push_back(fmt::format("{}={}", name, value));
  }
  if (missing.empty()) return fmt::format("its variant '{}' is gone (this spec has its values, never together)", label);
  return fmt::format("its variant '{}' is gone: no {} variant of this spec has {}", label, algorithm, spaced(missing));
}

// Every table but `tasks` with a task_id column (runs, robots, steps, trajectories,
// collisions, failures, ...): found, not listed, so a table added to the schema is
// renumbered too.
std::vector<std::string> tables_with_task_ids(sql::Database& db) {
  std::vector<std::string> out;
  for (sql::Statement q(db, "SELECT m.name FROM sqlite_master m JOIN pragma_table_info(m.name) c WHERE m.type = "
                            "'table' AND c.name = 'task_id' AND m.name != 'tasks' ORDER BY m.name");
       q.step();) {
    out.push_back(q.text(0));
  }
  return out;
}

// What the stored experiment and `spec` must share for one to grow into the other: the
// master seed, the canonical form, the defaults; and runs that only grow. The refusal, or "".
std::string experiment_refusal(sql::Database& db, const ExperimentSpec& spec, ExtensionPlan& plan) {
  sql::Statement e(db, "SELECT master_seed, runs, spec_canonical, (SELECT count(*) FROM tasks) FROM experiment");
  if (!e.step()) return "it holds no experiment";
  const std::string seed = e.text(0);
  const std::int64_t runs = e.integer(1);
  const std::string canonical = e.text(2);
  plan.stored_tasks = static_cast<std::size_t>(e.integer(3));
  if (seed != std::to_string(spec.master_seed)) {
    return fmt::format("the master seed differs ({}, this spec {})", seed, spec.master_seed);
  }
  if (canonical_line(canonical, "swarmbench-spec") != canonical_line(spec.canonical, "swarmbench-spec")) {
    return "its spec is in another canonical form";
  }
  if (canonical_line(canonical, "conditions:") != canonical_line(spec.canonical, "conditions:")) {
    return "its world and planner defaults differ from this build's";
  }
  if (spec.runs < runs) return fmt::format("it has {} runs and this spec {} (runs may grow, never shrink)", runs, spec.runs);
  if (canonical_line(canonical, "record") != canonical_line(spec.canonical, "record")) {
    return "its [record] settings differ (stored runs would lack what this spec records)";
  }
  const std::string stored_numerics = canonical_line(canonical, "numerics ");
  if (stored_numerics != canonical_line(spec.canonical, "numerics ")) {
    const std::string at = stored_numerics.empty() ? "numerics 1" : stored_numerics;
    return fmt::format("it ran at {} and this spec at numerics {} (docs/protocol.md §8.1){}", at,
                       static_cast<int>(spec.numerics),
                       stored_numerics.empty() && !spec.numerics_given
                           ? "; numerics 2 is the default since 2026-12-22: add `numerics = 1` to the spec to grow it"
                           : "");
  }
  return "";
}

// Each stored condition paired with the spec's of the same canonical text; the refusal
// naming the first that has none, or "".
std::string pair_conditions(sql::Database& db, const ExperimentSpec& spec, ExtensionPlan& plan) {
  std::vector<std::size_t> condition_hashes;
  for (sql::Statement c(db, "SELECT canonical FROM conditions ORDER BY condition"); c.step();) {
    condition_hashes.push_back(std::hash<std::string>{}(c.text(0)));
  }
  sql::Statement stored_condition(db, "SELECT canonical, label FROM conditions WHERE condition = ?");
  const auto stored_text = [&](std::size_t i, int column) {
    stored_condition.bind(1, static_cast<std::int64_t>(i));
    const std::string text = stored_condition.step() ? stored_condition.text(column) : std::string();
    stored_condition.reset();
    return text;
  };
  plan.condition = pair_by_identity(
      condition_hashes, [&](std::size_t i) { return stored_text(i, 0); }, spec.condition_count(),
      [&](std::size_t i) { return spec.condition(i).canonical; });
  for (std::size_t i = 0; i < condition_hashes.size(); ++i) {
    if (plan.condition[i] == unpaired) return gone_condition(spec, stored_text(i, 1), stored_text(i, 0));
  }
  return "";
}

// Each stored variant paired with the spec's of the same algorithm and resolved
// parameters; the refusal naming the first that has none, or "".
std::string pair_variants(sql::Database& db, const ExperimentSpec& spec, ExtensionPlan& plan) {
  std::vector<std::string> algorithms;
  std::vector<std::string> variant_labels;
  std::vector<ParamValues> params;
  for (sql::Statement v(db, "SELECT algorithm, label FROM variants ORDER BY variant"); v.step();) {
    algorithms.push_back(v.text(0));
    variant_labels.push_back(v.text(1));
  }
  params.resize(algorithms.size());
  for (sql::Statement p(db, "SELECT variant, name, value FROM variant_params"); p.step();) {
    const auto v = static_cast<std::size_t>(p.integer(0));
    if (v < params.size()) params[v][p.text(1)] = p.real(2);
  }
  std::vector<std::string> identities;
  std::vector<std::size_t> variant_hashes;
  for (std::size_t v = 0; v < algorithms.size(); ++v) {
    identities.push_back(variant_identity(algorithms[v], params[v]));
    variant_hashes.push_back(std::hash<std::string>{}(identities.back()));
  }
  plan.variant = pair_by_identity(
      variant_hashes, [&](std::size_t v) { return identities[v]; }, spec.variant_count(), [&](std::size_t v) {
        const std::string& algorithm = spec.variant_algorithm(v);
        return variant_identity(algorithm, resolved_params(algorithm, spec.variant(v).params));
      });
  for (std::size_t v = 0; v < identities.size(); ++v) {
    if (plan.variant[v] == unpaired) return gone_variant(spec, algorithms[v], variant_labels[v], params[v]);
  }
  return "";
}

}  // namespace

ExtensionPlan plan_extension(sql::Database& db, const ExperimentSpec& spec) {
  ExtensionPlan plan;
  plan.refusal = experiment_refusal(db, spec, plan);
  if (plan.refusal.empty()) plan.refusal = pair_conditions(db, spec, plan);
  if (plan.refusal.empty()) plan.refusal = pair_variants(db, spec, plan);
  // Every searcher probes every other's problems, so the stored traces lack a new one's.
  if (plan.refusal.empty() && spec.convergence_every > 0 && plan.variant.size() != spec.variant_count()) {
    plan.refusal = "it records convergence, and a spec that does may add conditions and runs but not algorithms "
                   "(the stored traces lack the new algorithms' solves)";
  }
  return plan;
}

void extend(sql::Database& db, const ExperimentSpec& spec, const ExtensionPlan& plan) {
  sql::Transaction tx(db);
  std::string created;
  {
    sql::Statement q(db, "SELECT created_utc FROM experiment");
    if (q.step()) created = q.text(0);
  }
  // Every stored task's id in the spec, from its (condition, variant, run).
  db.exec("CREATE TEMP TABLE task_map (old INTEGER PRIMARY KEY, new INTEGER NOT NULL)");
  {
    const std::size_t variants = spec.variant_count();
    const auto runs = static_cast<std::size_t>(spec.runs);
    sql::Statement put(db, "INSERT INTO temp.task_map VALUES (?, ?)");
    for (sql::Statement q(db, "SELECT task_id, condition, variant, run FROM tasks"); q.step();) {
      const std::int64_t c = q.integer(1);
      const std::int64_t v = q.integer(2);
      const std::int64_t run = q.integer(3);
      if (c < 0 || static_cast<std::size_t>(c) >= plan.condition.size() || v < 0 ||
          static_cast<std::size_t>(v) >= plan.variant.size() || run < 1 || run > spec.runs) {
        throw Error(fmt::format("--db: {}: task {} names condition {}, variant {}, run {}, which its experiment does "
                                "not have; the database was edited or damaged, refusing to add to it",
                                db.path(), q.integer(0), c, v, run));
      }
      const std::size_t condition = plan.condition[static_cast<std::size_t>(c)];
      const std::size_t variant = plan.variant[static_cast<std::size_t>(v)];
      const std::size_t id = (condition * runs + static_cast<std::size_t>(run - 1)) * variants + variant;  // spec.task(id)
      put.bind(1, q.integer(0)).bind(2, static_cast<std::int64_t>(id)).run();
    }
  }
  for (const std::string& t : tables_with_task_ids(db)) {
    // Through negative ids, so that no row takes an id another row still holds.
    db.exec(fmt::format("UPDATE {0} SET task_id = -1 - (SELECT new FROM temp.task_map WHERE old = {0}.task_id)", t));
    db.exec(fmt::format("UPDATE {} SET task_id = -1 - task_id", t));
  }
  // The solver of each anytime trace is a variant index.
  if (spec.convergence_every > 0) {
    sql::Statement put(db, "UPDATE convergence SET solver = ? WHERE solver = ?");
    for (std::size_t v = 0; v < plan.variant.size(); ++v) {
      put.bind(1, -1 - static_cast<std::int64_t>(plan.variant[v])).bind(2, static_cast<std::int64_t>(v)).run();
    }
    db.exec("UPDATE convergence SET solver = -1 - solver");
  }
  db.exec("DROP TABLE temp.task_map; DELETE FROM experiment; DELETE FROM conditions; DELETE FROM variant_params; "
          "DELETE FROM variants; DELETE FROM tasks");
  store_rows::insert_experiment(db, spec, created);
  store_rows::insert_conditions_and_tasks(db, spec);
  store_rows::insert_variants(db, spec);
  tx.commit();
}

}  // namespace swarmbench
