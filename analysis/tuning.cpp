#include "analysis/tuning.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "algorithms/registry.hpp"
#include "core/error.hpp"

namespace swarmbench {
namespace {

// Ranks 1..n of values (ascending), ties sharing their mean rank.
std::vector<double> ranks(const std::vector<double>& values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return values[a] < values[b]; });
  std::vector<double> r(values.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && values[order[j + 1]] == values[order[i]]) ++j;
    const double mean = (static_cast<double>(i + j) / 2.0) + 1.0;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = mean;
    i = j + 1;
  }
  return r;
}

}  // namespace

std::vector<std::string> swept_algorithms(sql::Database& db) {
  std::vector<std::string> out;
  sql::Statement q(db, "SELECT algorithm FROM variants GROUP BY algorithm ORDER BY min(variant)");
  while (q.step()) out.push_back(q.text(0));
  return out;
}

std::vector<TunedVariant> rank_variants(sql::Database& db, const std::string& algorithm) {
  std::vector<TunedVariant> v;
  std::vector<long long> ids;  // database variant ids of v's entries
  {
    sql::Statement q(db, "SELECT label, algorithm, params_json, variant FROM variants ORDER BY variant");
    while (q.step()) {
      TunedVariant t;
      t.label = q.text(0);
      t.algorithm = q.text(1);
      t.params_json = q.text(2);
      if (!algorithm.empty() && t.algorithm != algorithm) continue;
      v.push_back(t);
      ids.push_back(q.integer(3));
    }
  }
  if (v.empty()) throw Error(fmt::format("tune: {} holds no variant of '{}'", db.path(), algorithm));
  std::map<long long, std::size_t> index;
  for (std::size_t j = 0; j < ids.size(); ++j) index[ids[j]] = j;
  std::size_t conditions = 0;
  {
    sql::Statement q(db, "SELECT count(*) FROM conditions");
    q.step();
    conditions = static_cast<std::size_t>(q.integer(0));
  }
  // means[condition][variant] for each metric
  std::vector<std::vector<double>> atpd(conditions, std::vector<double>(v.size(), 0.0));
  std::vector<std::vector<double>> autd = atpd;
  std::vector<std::vector<int>> runs(conditions, std::vector<int>(v.size(), 0));
  sql::Statement q(db,
                   "SELECT tasks.condition, tasks.variant, count(*), avg(runs.tpd), avg(runs.autd) FROM runs "
                   "JOIN tasks USING (task_id) GROUP BY tasks.condition, tasks.variant");
  while (q.step()) {
    const auto c = static_cast<std::size_t>(q.integer(0));
    const auto found = index.find(q.integer(1));
    if (found == index.end()) continue;  // another algorithm's
    const std::size_t j = found->second;
    runs.at(c).at(j) = static_cast<int>(q.integer(2));
    atpd[c][j] = q.real(3);
    autd[c][j] = q.real(4);
  }
  for (std::size_t c = 0; c < conditions; ++c) {
    for (std::size_t j = 0; j < v.size(); ++j) {
      if (runs[c][j] == 0) throw Error(fmt::format("tune: variant '{}' has no stored run in condition {}; finish the "
                                                   "sweep first (run the same command again)", v[j].label, c));
      v[j].runs += runs[c][j];
      v[j].atpd += atpd[c][j] / static_cast<double>(conditions);
      v[j].autd += autd[c][j] / static_cast<double>(conditions);
    }
    for (const auto* metric : {&atpd, &autd}) {
      const std::vector<double> r = ranks((*metric)[c]);
      for (std::size_t j = 0; j < v.size(); ++j) v[j].score += r[j] / static_cast<double>(2 * conditions);
    }
  }
  for (TunedVariant& t : v) {
    sql::Statement p(db, "SELECT name, value FROM variant_params JOIN variants USING (variant) WHERE label = ?");
    p.bind(1, t.label);
    ParamValues stored;
    while (p.step()) stored[p.text(0)] = p.real(1);
    t.is_default = stored == resolved_params(t.algorithm, {});
  }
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
