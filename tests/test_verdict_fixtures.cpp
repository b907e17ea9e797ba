// The verdicts of protocol §7 on four real experiments (table1, fairness, fig6, fig8),
// against an independent SciPy implementation written from the protocol's text
// (tests/fixtures/make_verdict_fixtures.py): every p-value, effect, interval and power
// figure of the claims, the pairwise comparisons and the ranks agrees to 1e-9, and every
// verdict is the same word.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "analysis/claims.hpp"
#include "analysis/ranks.hpp"

namespace swarmbench {
namespace {

const std::string folder = std::string(SWARMBENCH_SOURCE_DIR) + "/tests/fixtures/verdicts/";

// A CSV without quoted fields (the fixtures have none), as rows of named fields.
std::vector<std::map<std::string, std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  auto split = [](const std::string& line) {
    std::vector<std::string> out;
    std::stringstream s(line);
    std::string field;
    while (std::getline(s, field, ',')) out.push_back(field);
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = split(line);
    if (fields.size() != header.size()) throw std::runtime_error(path + ": a row of another width: " + line);
    auto& row = rows.emplace_back();
    for (std::size_t i = 0; i < header.size(); ++i) row[header[i]] = fields[i];
  }
  return rows;
}

RunSet read_runs(const std::string& experiment) {
  RunSet s;
  s.experiment = experiment;
  for (const auto& f : read_csv(folder + experiment + ".runs.csv")) {
    const auto c = static_cast<std::size_t>(std::stoul(f.at("condition")));
    const auto v = static_cast<std::size_t>(std::stoul(f.at("variant")));
    if (c >= s.conditions.size()) s.conditions.resize(c + 1);
    if (v >= s.variants.size()) s.variants.resize(v + 1);
    s.conditions[c] = {f.at("label"), std::stoi(f.at("problem")), std::stoi(f.at("robots")), std::stoi(f.at("obstacles")),
                       std::stod(f.at("speed")), f.at("group"), std::stoi(f.at("horizon")), std::stod(f.at("screen_cost"))};
    s.variants[v] = f.at("variant_label");
    RunRecord r;
    r.task = std::stoll(f.at("task"));
    r.condition = c;
    r.variant = v;
    r.run = std::stoi(f.at("run"));
    r.world_seed = std::stoull(f.at("world_seed"));
    r.tpd = std::stod(f.at("tpd"));
    r.autd = std::stod(f.at("autd"));
    r.t50 = std::stod(f.at("t50"));
    r.capture_time = std::stod(f.at("capture_time"));
    r.success = f.at("success") == "1";
    r.robots = std::stoi(f.at("robots"));
    r.steps = std::stoi(f.at("steps"));
    r.box_blocked = std::stoi(f.at("box_blocked"));
    r.box_swept = std::stoi(f.at("box_swept"));
    r.robot_collisions = std::stoi(f.at("robot_collisions"));
    r.wall = std::stoi(f.at("wall"));
    r.evaluations = std::stod(f.at("evaluations"));
    r.screens = std::stod(f.at("screens"));
    s.runs.push_back(r);
  }
  s.tasks = s.runs.size();
  return s;
}

void expect_near(const std::map<std::string, std::string>& row, const std::string& field, double ours,
                 const std::string& where) {
  const std::string& text = row.at(field);
  if (text.empty()) {
    EXPECT_TRUE(std::isnan(ours)) << where << " " << field << ": SciPy has none, we have " << ours;
    return;
  }
  const double theirs = std::stod(text);
  EXPECT_NEAR(ours, theirs, 1e-9 * std::max(1.0, std::abs(theirs))) << where << " " << field;
}

void expect_paired(const std::map<std::string, std::string>& row, const PairedEffect& e, const std::string& where) {
  EXPECT_EQ(std::to_string(e.units), row.at("units")) << where;
  EXPECT_EQ(std::to_string(e.pairs), row.at("pairs")) << where;
  const std::vector<std::pair<std::string, double>> values{
      {"z", e.z},           {"p", e.p},           {"p_holm", e.p_holm},   {"tost_p", e.tost_p},
      {"tost_holm", e.tost_holm}, {"effect", e.ratio.estimate}, {"effect_lo", e.ratio.lo}, {"effect_hi", e.ratio.hi},
      {"ps", e.lower.estimate},   {"ps_lo", e.lower.lo},      {"ps_hi", e.lower.hi},   {"mde", e.mde_ratio},
      {"mde_ps", e.mde_lower}};
  for (const auto& [field, ours] : values) expect_near(row, field, ours, where);
}

class VerdictFixtures : public ::testing::TestWithParam<std::string> {};

TEST_P(VerdictFixtures, EqualSciPyToOneInABillion) {
  const RunSet s = read_runs(GetParam());
  const auto expected = read_csv(folder + GetParam() + ".expected.csv");
  std::map<std::string, const std::map<std::string, std::string>*> by_key;
  std::size_t claims = 0;
  std::size_t comparisons = 0;
  std::size_t ranks = 0;
  for (const auto& row : expected) {
    by_key[row.at("table") + "|" + row.at("group") + "|" + row.at("id") + "|" + row.at("first") + "|" + row.at("second")] =
        &row;
  }
  auto find = [&](const std::string& key) -> const std::map<std::string, std::string>& {
    const auto it = by_key.find(key);
    if (it == by_key.end()) throw std::runtime_error("SciPy has no row " + key);
    return *it->second;
  };
  for (const ClaimResult& c : judge_claims(s)) {
    if (!c.paired && !c.trend) continue;
    const std::string key = "claims|" + c.group + "|" + c.id + "|hbmo-tabu|" + (c.rival.empty() ? "-" : c.rival);
    const auto& row = find(key);
    ++claims;
    EXPECT_EQ(verdict_name(c.verdict), row.at("verdict")) << key;
    EXPECT_EQ(verdict_name(c.claim_verdict), row.at("claim_verdict")) << key;
    if (c.paired) expect_paired(row, *c.paired, key);
    if (c.trend) {
      const TrendEffect& e = *c.trend;
      EXPECT_EQ(std::to_string(e.units), row.at("units")) << key;
      EXPECT_EQ(std::to_string(e.blocks), row.at("pairs")) << key;
      for (const auto& [field, ours] : std::vector<std::pair<std::string, double>>{
               {"z", e.z}, {"p", e.p}, {"p_holm", e.p_holm}, {"tost_p", e.tost_p}, {"tost_holm", e.tost_holm},
               {"effect", e.rho.estimate}, {"effect_lo", e.rho.lo}, {"effect_hi", e.rho.hi}, {"mde", e.mde_rho}}) {
        expect_near(row, field, ours, key);
      }
    }
  }
  for (const PairComparison& c : compare_all_pairs(s)) {
    const std::string key =
        "comparisons|" + c.group + "|" + metric_name(c.metric) + "|" + s.variants[c.a] + "|" + s.variants[c.b];
    const auto& row = find(key);
    ++comparisons;
    EXPECT_EQ(comparison_verdict_name(c.verdict), row.at("verdict")) << key;
    expect_paired(row, c.effect, key);
  }
  for (const Metric m : {Metric::atpd, Metric::autd}) {
    const RankTest r = rank_treatments(s, m);
    for (std::size_t t = 0; t < r.treatments.size(); ++t) {
      const std::string key = std::string("ranks||") + metric_name(m) + "|" + r.treatments[t] + "|";
      const auto& row = find(key);
      ++ranks;
      EXPECT_EQ(std::to_string(r.blocks), row.at("units")) << key;
      expect_near(row, "z", r.friedman.statistic, key);
      expect_near(row, "p", r.friedman.p_value, key);
      expect_near(row, "effect", r.friedman.mean_ranks[t], key);
      expect_near(row, "effect_lo", r.critical_difference, key);
    }
  }
  // Every SciPy row was matched by one of ours.
  EXPECT_EQ(claims + comparisons + ranks, expected.size());
  EXPECT_GT(claims, 0U);
}

INSTANTIATE_TEST_SUITE_P(RealExperiments, VerdictFixtures, ::testing::Values("table1", "fairness", "fig6", "fig8"));

}  // namespace
}  // namespace swarmbench
