#include "analysis/paper_figures.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "analysis/statistics.hpp"

namespace swarmbench {
namespace {

// The paper's number for a figure kind along an axis, or 0 where it has none.
int paper_number(const std::string& kind, WorldAxis axis) {
  if (kind == "autd_steps") return axis == WorldAxis::speed ? 6 : axis == WorldAxis::robots ? 7 : 0;
  if (kind == "autd_time") return axis == WorldAxis::robots ? 10 : axis == WorldAxis::obstacles ? 11 : 0;
  if (kind == "atpd") return axis == WorldAxis::robots ? 8 : axis == WorldAxis::obstacles ? 9 : 0;
  return 0;
}

std::string figure_prefix(const std::string& kind, WorldAxis axis) {
  const int n = paper_number(kind, axis);
  return n > 0 ? fmt::format("Figure {} of the paper: ", n) : std::string();
}

std::string level_text(double v) { return fmt::format("{:g}", v); }

std::string levels_text(const std::vector<double>& levels) {
  std::string out;
  for (const double l : levels) out += (out.empty() ? "" : ", ") + level_text(l);
  return out;
}

// Per level of `axis`, the curves of `variant`'s runs (their UTD, or their planning time).
std::vector<std::vector<const std::vector<double>*>> curves_by_level(const RunSet& s,
                                                                      const std::map<long long, StepCurve>& curves,
                                                                      WorldAxis axis, std::size_t variant, bool time) {
  const std::vector<double> levels = s.levels(axis);
  std::vector<std::vector<const std::vector<double>*>> out(levels.size());
  for (const RunRecord& r : s.runs) {
    const auto c = curves.find(r.task);
    if (r.variant != variant || c == curves.end() || c->second.utd.empty()) continue;
    const double level = axis_value(s.conditions[r.condition], axis);
    const auto at = static_cast<std::size_t>(std::lower_bound(levels.begin(), levels.end(), level) - levels.begin());
    out[at].push_back(time ? &c->second.planning_cpu : &c->second.utd);
  }
  return out;
}

// AUTD(t) of one algorithm, a line per level of `axis`, against steps or planning time.
Figure autd_curves(const RunSet& s, const std::map<long long, StepCurve>& curves, const FigureWriter& w,
                   WorldAxis axis, std::size_t variant, bool against_time) {
  const std::string kind = against_time ? "autd_time" : "autd_steps";
  const std::string stem = fmt::format("{}_{}_{}", kind, axis_name(axis), file_safe(s.variants[variant]));
  const std::vector<double> levels = s.levels(axis);
  const auto utd = curves_by_level(s, curves, axis, variant, false);
  const auto time = curves_by_level(s, curves, axis, variant, true);
  const char* sym = axis_symbol(axis);
  std::ostringstream data;
  data << fmt::format("# {}, per {} (blocks separated by two blank lines): t, mean planning CPU ms up to t, "
                      "mean AUTD(t), 95% band lo hi; runs\n",
                      s.variants[variant], sym);
  std::vector<std::string> plots;
  for (std::size_t l = 0; l < levels.size(); ++l) {
    const std::vector<stats::BandPoint> u = stats::mean_band(utd[l], stats::AfterEnd::zero);
    const std::vector<stats::BandPoint> ms = stats::mean_band(time[l], stats::AfterEnd::last);
    data << fmt::format("# {} = {}: {} runs\n", sym, level_text(levels[l]), utd[l].size());
    for (std::size_t t = 0; t < u.size(); ++t) {
      data << fmt::format("{} {} {} {} {}\n", t, 1e3 * ms[t].mean, u[t].mean, u[t].lo, u[t].hi);
    }
    data << "\n\n";
    const int x = against_time ? 2 : 1;
    plots.push_back(fmt::format("'{0}.dat' index {1} using {2}:4:5 with filledcurves fs transparent solid 0.15 "
                                "noborder lc {3} notitle, '' index {1} using {2}:3 with lines lw 2 lc {3} title '{4} = {5}'",
                                stem, l, x, l + 1, sym, level_text(levels[l])));
  }
  w.write(stem + ".dat", data.str());
  const std::string title = fmt::format("{}AUTD against {}, {}; a line per {}", figure_prefix(kind, axis),
                                        against_time ? "planning time" : "steps", s.variants[variant], sym);
  std::string plot = fmt::format("set title {}\nset xlabel '{}'\nset ylabel 'AUTD(t) (distance units)'\n"
                                 "set key top right\nset grid\nset yrange [0:*]\nplot ",
                                 gp_quoted(title), against_time ? "planning CPU time up to t (ms)" : "t (steps)");
  plot += gp_joined(plots);
  const std::string caption =
      fmt::format("{}AUTD(t) of {} against {} for {} = {}, pooled over the other axes; mean over runs with a 95% band",
                  figure_prefix(kind, axis), s.variants[variant],
                  against_time ? "the planning CPU time spent up to t" : "steps", sym, levels_text(levels));
  return {{stem, caption}, gp_terminals(stem, plot)};
}

// Mean ATPD with 95% error bars against `x`: a line per level of `series` for one
// algorithm, or (series == nullptr) a line per algorithm.
Figure atpd_against(const RunSet& s, const FigureWriter& w, WorldAxis x, const WorldAxis* series,
                    std::size_t variant) {
  const std::string stem = series ? fmt::format("atpd_{}_{}", axis_name(x), file_safe(s.variants[variant]))
                                  : fmt::format("atpd_{}", axis_name(x));
  const std::vector<double> xs = s.levels(x);
  const std::vector<double> lines = series ? s.levels(*series) : std::vector<double>{};
  const std::size_t count = series ? lines.size() : s.variants.size();
  std::ostringstream data;
  data << fmt::format("# per {} (blocks separated by two blank lines): {}, mean TPD, 95% lo hi, runs\n",
                      series ? axis_symbol(*series) : "algorithm", axis_symbol(x));
  std::vector<std::string> plots;
  for (std::size_t l = 0; l < count; ++l) {
    const std::string name = series ? fmt::format("{} = {}", axis_symbol(*series), level_text(lines[l])) : s.variants[l];
    data << "# " << name << "\n";
    for (const double xv : xs) {
      double sum = 0.0;
      double squares = 0.0;
      std::size_t runs = 0;
      for (const RunRecord& r : s.runs) {
        const ConditionInfo& c = s.conditions[r.condition];
        const bool in_line = series ? r.variant == variant && axis_value(c, *series) == lines[l] : r.variant == l;
        if (!in_line || axis_value(c, x) != xv) continue;
        sum += r.tpd;
        squares += r.tpd * r.tpd;
        ++runs;
      }
      if (runs == 0) continue;
      const stats::BandPoint b = stats::mean_interval(sum, squares, static_cast<double>(runs));
      data << fmt::format("{} {} {} {} {}\n", xv, b.mean, b.lo, b.hi, runs);
    }
    data << "\n\n";
    plots.push_back(fmt::format("'{}.dat' index {} using 1:2:3:4 with yerrorlines lw 2 pt 7 ps 0.6 title {}", stem, l,
                                gp_quoted(name)));
  }
  w.write(stem + ".dat", data.str());
  const std::string who = series ? s.variants[variant] : "every algorithm";
  const std::string title = fmt::format("{}ATPD against {}, {}", figure_prefix("atpd", x), axis_symbol(x), who);
  std::string plot = fmt::format("set title {}\nset xlabel '{} ({})'\nset ylabel 'ATPD (distance units)'\n"
                                 "set key outside right\nset grid\nset offsets graph 0.03, graph 0.03, 0, 0\nplot ",
                                 gp_quoted(title), axis_symbol(x),
                                 x == WorldAxis::speed ? "distance units per step" : x == WorldAxis::robots ? "robots" : "obstacles");
  plot += gp_joined(plots);
  const std::string caption = fmt::format("{}ATPD of {} against {} = {}{}; mean over runs with 95% error bars",
                                          figure_prefix("atpd", x), who, axis_symbol(x), levels_text(xs),
                                          series ? fmt::format(", a line per {}", axis_symbol(*series)) : "");
  return {{stem, caption}, gp_terminals(stem, plot)};
}

std::vector<Figure> figures_of(const RunSet& s, const std::map<long long, StepCurve>& curves, const FigureWriter& w) {
  std::vector<Figure> out;
  if (s.variants.size() > max_variants) return out;
  std::vector<WorldAxis> varied;
  for (const WorldAxis a : {WorldAxis::speed, WorldAxis::robots, WorldAxis::obstacles}) {
    if (s.levels(a).size() >= 2) varied.push_back(a);
  }
  for (const WorldAxis a : varied) {
    for (std::size_t v = 0; v < s.variants.size(); ++v) {
      out.push_back(autd_curves(s, curves, w, a, v, false));
      if (a != WorldAxis::speed) out.push_back(autd_curves(s, curves, w, a, v, true));
    }
  }
  const bool grid = s.levels(WorldAxis::robots).size() >= 2 && s.levels(WorldAxis::obstacles).size() >= 2;
  for (const WorldAxis a : varied) {
    const WorldAxis other = a == WorldAxis::robots ? WorldAxis::obstacles : WorldAxis::robots;
    if (grid && a != WorldAxis::speed) {
      for (std::size_t v = 0; v < s.variants.size(); ++v) out.push_back(atpd_against(s, w, a, &other, v));
    } else {
      out.push_back(atpd_against(s, w, a, nullptr, 0));
    }
  }
  return out;
}

}  // namespace

std::vector<Figure> paper_figures(const RunSet& s, const std::map<long long, StepCurve>& curves,
                                  const FigureWriter& w) {
  std::vector<Figure> out = figures_of(s, curves, w);
  const std::vector<std::string> groups = s.groups();
  if (groups.size() > 1) {
    std::string all;
    for (const std::string& g : groups) all += (all.empty() ? "" : ", ") + g;
    for (Figure& f : out) f.file.caption += "; pooled over " + all;
  }
  return out;
}

}  // namespace swarmbench
