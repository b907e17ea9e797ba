#include "analysis/claims_listing.hpp"

#include <cmath>

#include <fmt/format.h>

#include "analysis/claims.hpp"
#include "analysis/text_table.hpp"
#include "experiments/store.hpp"

namespace swarmbench {
namespace {

// What an inconclusive row could have detected: the smallest effect with 80% power.
std::string detectable_effect(const ClaimResult& c) {
  if (c.verdict != Verdict::inconclusive) return "";
  if (c.paired) return fmt::format("; detectable with 80% power: ratio {}", cell_fixed(c.paired->mde_ratio, 3));
  if (c.trend) return fmt::format("; detectable with 80% power: rho {}", cell_fixed(c.trend->mde_rho, 3));
  return "";
}

}  // namespace

void print_claims(const std::string& database, const VerdictSettings& settings, std::ostream& out) {
  validate(settings);
  sql::Database db = open_results(database);
  const RunSet s = load_runs(db);
  TextTable t;
  t.header = {"claim", "", "conditions", "against", "verdict", "claim verdict", "effect [95% CI]", "p (Holm)", "note"};
  for (const ClaimResult& c : judge_claims(s, settings)) {
    const double p_holm = c.paired ? c.paired->p_holm : c.trend ? c.trend->p_holm : NAN;
    t.rows.push_back({c.id, c.claim, c.group, c.rival.empty() ? "-" : c.rival, verdict_name(c.verdict),
                      verdict_name(c.claim_verdict),
                      c.verdict == Verdict::not_tested ? c.test : c.effect + detectable_effect(c), cell_sci(p_holm),
                      c.note.empty() ? "-" : c.note});
  }
  out << fmt::format("{}: the paper's claims ({} runs; protocol section 7: alpha = {:g} two-sided, margin {:g} on the "
                     "median ratio, Holm over every claim row; tests, intervals and power: swarmbench report)\n\n",
                     s.experiment, s.runs.size(), settings.alpha, settings.margin);
  t.write_markdown(out);
}

}  // namespace swarmbench
