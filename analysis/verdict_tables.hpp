#pragma once
// The report's verdict tables (protocol §7), each a TextTable: the leaderboard that opens
// an experiment's page, the claims, every pairwise comparison and the ranks.
#include <string>
#include <vector>

#include "analysis/run_records.hpp"
#include "analysis/text_table.hpp"
#include "analysis/verdict_settings.hpp"

namespace swarmbench {

struct Leaderboard {
  std::vector<TextTable> tables;   // per metric: the ranks, then each pair's verdict
  std::vector<std::string> notes;  // sentences: the family, the unit, where ranks and paired tests disagree
};
Leaderboard leaderboard(const RunSet& s, const VerdictSettings& v);

TextTable claims_table(const RunSet& s, const VerdictSettings& v);
TextTable comparisons_table(const RunSet& s, const VerdictSettings& v);
TextTable ranks_table(const RunSet& s, const VerdictSettings& v);

}  // namespace swarmbench
