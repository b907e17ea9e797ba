#include "analysis/tuning.hpp"

#include <algorithm>
#include <map>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "algorithms/registry.hpp"
#include "analysis/cell_means.hpp"
#include "analysis/statistics.hpp"
#include "core/error.hpp"

namespace swarmbench {
std::vector<std::string> swept_algorithms(sql::Database& db) {
  std::vector<std::string> out;
  sql::Statement q(db, "SELECT algorithm FROM variants GROUP BY algorithm ORDER BY min(variant)");
  while (q.step()) out.push_back(q.text(0));
  return out;
}

namespace {

// The variants of `algorithm` (every variant when empty), in database order, with the
// index of each in the run set's variants.
std::vector<TunedVariant> variants_of(sql::Database& db, const std::string& algorithm, std::vector<std::size_t>& index) {
  std::vector<TunedVariant> v;
  sql::Statement q(db, "SELECT label, algorithm, params_json, variant FROM variants ORDER BY variant");
  while (q.step()) {
    TunedVariant t;
    t.label = q.text(0);
    t.algorithm = q.text(1);
    t.params_json = q.text(2);
    if (!algorithm.empty() && t.algorithm != algorithm) continue;
    v.push_back(t);
    index.push_back(static_cast<std::size_t>(q.integer(3)));
  }
  if (v.empty()) throw Error(fmt::format("tune: {} holds no variant of '{}'", db.path(), algorithm));
  return v;
}

// Whether the variant's stored parameters are the registry's current defaults.
bool has_default_params(sql::Database& db, const TunedVariant& t) {
  sql::Statement p(db, "SELECT name, value FROM variant_params JOIN variants USING (variant) WHERE label = ?");
  p.bind(1, t.label);
  ParamValues stored;
  while (p.step()) stored[p.text(0)] = p.real(1);
  return stored == resolved_params(t.algorithm, {});
}

}  // namespace

std::vector<TunedVariant> rank_sweep_settings(sql::Database& db, const std::string& algorithm) {
  std::vector<std::size_t> index;  // each entry's variant in the run set
  std::vector<TunedVariant> v = variants_of(db, algorithm, index);
  const RunSet s = load_runs_or_layout(db);
  const std::vector<std::vector<CellRuns>> cells = cells_of(s);
  const std::size_t conditions = cells.size();
  for (std::size_t c = 0; c < conditions; ++c) {
    std::vector<double> atpd(v.size());  // the variants' means in this condition
    std::vector<double> autd(v.size());
    for (std::size_t j = 0; j < v.size(); ++j) {
      const RunTotals& cell = cells[c].at(index[j]).totals;
      if (cell.runs == 0) throw Error(fmt::format("tune: variant '{}' has no stored run in condition {}; finish the "
                                                  "sweep first (run the same command again)", v[j].label, c));
      atpd[j] = cell.mean(cell.tpd);
      autd[j] = cell.mean(cell.autd);
      v[j].runs += cell.runs;
      v[j].atpd += atpd[j] / static_cast<double>(conditions);
      v[j].autd += autd[j] / static_cast<double>(conditions);
    }
    for (const std::vector<double>* metric : {&atpd, &autd}) {
      const std::vector<double> r = stats::mid_ranks(*metric);
      for (std::size_t j = 0; j < v.size(); ++j) v[j].score += r[j] / static_cast<double>(2 * conditions);
    }
  }
  for (TunedVariant& t : v) t.is_default = has_default_params(db, t);
  std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.score < b.score; });
  return v;
}

void print_ranking(const std::vector<TunedVariant>& ranking, std::size_t top, std::ostream& out) {
  fmt::print(out, "{:>4} {:>7} {:>10} {:>10} {:>5}  {}\n", "rank", "score", "ATPD", "AUTD", "runs",
             "variant (score: mean rank over conditions x {ATPD, AUTD}; * = the current defaults)");
  for (std::size_t i = 0; i < ranking.size(); ++i) {
    const TunedVariant& t = ranking[i];
    if (i >= top && !t.is_default) continue;
    fmt::print(out, "{:>4} {:>7.2f} {:>10.2f} {:>10.2f} {:>5}  {}{}\n", i + 1, t.score, t.atpd, t.autd, t.runs,
               t.label, t.is_default ? " *" : "");
  }
}

}  // namespace swarmbench
