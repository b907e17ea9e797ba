#pragma once
// `swarmbench claims DB`: the verdicts on the paper's claims as one Markdown table, in
// short (the report's claims table also gives each test and the rows it used).
#include <ostream>
#include <string>

#include "analysis/verdict_settings.hpp"

namespace swarmbench {

// Throws Error for invalid settings, or a missing or foreign database or one with no
// stored runs, before printing anything.
void print_claims(const std::string& database, const VerdictSettings& settings, std::ostream& out);

}  // namespace swarmbench
