#pragma once
// `swarmbench report DB... -o DIR`: from results databases alone, per experiment a
// folder DIR/<experiment>/ with the summary table (means with 95% bootstrap intervals,
// per-robot ATPD, success, collisions by kind, costs per step; the paper's values beside
// for Table 1), the pairwise comparisons (paired Wilcoxon, Holm, Vargha-Delaney A), the
// Friedman ranks with Nemenyi's critical difference, the claims C1-C8 with their
// verdicts, the failed tasks, and every run's provenance (seeds, parameters, version, host); each table
// as Markdown, CSV and LaTeX; the figures of analysis/figures.hpp; an index.md per
// experiment and for DIR, and DIR/index.html with the tables and the figures. Every
// file is written whole or not at all (AtomicFile).
#include <ostream>
#include <string>
#include <vector>

#include "analysis/verdict_settings.hpp"

namespace swarmbench {

struct ReportSummary {
  std::vector<std::string> files;     // every file written
  std::vector<std::string> warnings;  // one line per experiment with failed or missing tasks
};

// Throws Error for a missing or foreign database or one with no stored runs, before
// anything is written. Failed tasks (table failures) are listed in failures.md/csv/tex
// and counted on the experiment's page; they and tasks not run yet leave their
// (condition, run) blocks incomplete, which every paired comparison leaves out.
ReportSummary write_report(const std::vector<std::string>& databases, const std::string& dir,
                           const VerdictSettings& settings = {});

// `swarmbench claims DB`: the claims' verdicts as a Markdown table, in short (the
// report's claims table also gives each test and the rows it used).
void print_claims(const std::string& database, const VerdictSettings& settings, std::ostream& out);

}  // namespace swarmbench
