#pragma once
// The settings of the verdict method (protocol §7.3): one alpha, two-sided, so alpha / 2
// in each direction, and the practical margins below which an effect is negligible.
namespace swarmbench {

struct VerdictSettings {
  double alpha = 0.05;      // two-sided; each one-sided test (TOST's included) at alpha / 2
  double margin = 0.02;     // on the median ratio: within [1 / 1.02, 1.02] is negligible
  double rho_margin = 0.1;  // on a trend's within-block Spearman rho
};

// Throws Error naming the field and its range unless 0 < alpha < 1, 0 < margin < 1 and
// 0 < rho_margin < 1.
void validate(const VerdictSettings& v);

}  // namespace swarmbench
