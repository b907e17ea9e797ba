#pragma once
// The paper's Figures 6-11 (protocol section 6), drawn from any experiment that varies
// their axis, one figure per algorithm, each line the mean over runs with a 95% band or
// error bars:
// - AUTD(t) against steps, one line per value of v, n or m, pooled over the other axes
//   (Fig. 6: v; Fig. 7: n);
// - AUTD(t) against the planning CPU time spent up to t (Fig. 10: n; Fig. 11: m);
// - ATPD against n, one line per m (Fig. 8), and against m, one line per n (Fig. 9);
//   where only one of them varies, one line per algorithm.
// Per-algorithm figures are drawn for up to `max_variants` algorithms: a sweep's many
// settings are shown by heat maps instead (analysis/comparison_figures.hpp).
#include <map>
#include <vector>

#include "analysis/gnuplot.hpp"
#include "analysis/run_records.hpp"

namespace swarmbench {

inline constexpr std::size_t max_variants = 8;

// Writes the figures' data files through `w` and returns the figures to draw.
std::vector<Figure> paper_figures(const RunSet& s, const std::map<long long, StepCurve>& curves,
                                  const FigureWriter& w);

}  // namespace swarmbench
