#include "analysis/comparison_figures.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <sstream>

#include <fmt/format.h>

#include "analysis/claims.hpp"
#include "analysis/ranks.hpp"
#include "analysis/statistics.hpp"

namespace swarmbench {
namespace {

Figure cd_diagram(const RankTest& ranks, const FigureWriter& w) {
  const Metric metric = ranks.metric;
  const std::string stem = metric == Metric::atpd ? "cd_atpd" : "cd_autd";
  const std::vector<double>& r = ranks.friedman.mean_ranks;
  std::vector<std::size_t> order(r.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return r[a] < r[b]; });
  const auto k = static_cast<double>(r.size());
  const double cd = ranks.critical_difference;
  std::ostringstream data;
  data << fmt::format("# Friedman mean ranks of {} over {} worlds (1 = lowest), each distinct run once; Nemenyi CD = {}\n",
                      metric_name(metric), ranks.blocks, cd);
  for (const std::size_t v : order) data << fmt::format("{} \"{}\"\n", r[v], ranks.treatments[v]);
  w.write(stem + ".dat", data.str());

  std::ostringstream gp;
  const double step = 0.14;
  const std::size_t half = (order.size() + 1) / 2;
  gp << fmt::format("set title {}\nunset key\nunset ytics\nunset xtics\nset border 0\n"
                    "set xrange [{}:{}]\nset yrange [{}:0.45]\nset arrow from 1,0 to {},0 nohead lw 1.5\n",
                    gp_quoted(fmt::format("Critical difference of {} ranks (Nemenyi, alpha = 0.05; rank 1 = lowest)",
                                          metric_name(metric))),
                    1.0 - 0.45 * (k - 1.0), k + 0.45 * (k - 1.0), -(static_cast<double>(half) + 1.0) * step - 0.05, k);
  for (std::size_t i = 1; i <= r.size(); ++i) {  // the rank axis: ticks above the line
    gp << fmt::format("set arrow from {0},0 to {0},0.04 nohead lw 1.5\nset label '{0}' at {0},0.09 center\n", i);
  }
  gp << fmt::format("set arrow from 1,0.3 to {},0.3 heads size screen 0.008,90 lw 2\n", 1.0 + cd);
  gp << fmt::format("set label {} at {},0.37 center\n", gp_quoted(fmt::format("CD = {:.3f}", cd)), 1.0 + cd / 2.0);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const bool left = i < half;
    const std::size_t row = left ? i : order.size() - 1 - i;
    const double y = -(static_cast<double>(row) + 1.0) * step;
    const double end = left ? 1.0 - 0.1 * (k - 1.0) : k + 0.1 * (k - 1.0);
    const double rank = r[order[i]];
    gp << fmt::format("set arrow from {0},0 to {0},{1} nohead lw 1\nset arrow from {0},{1} to {2},{1} nohead lw 1\n",
                      rank, y, end);
    gp << fmt::format("set label {} at {},{} {}\n", gp_quoted(fmt::format("{} ({:.2f})", ranks.treatments[order[i]], rank)),
                      left ? end - 0.05 : end + 0.05, y, left ? "right" : "left");
  }
  // Cliques: maximal runs of neighbours (in rank order) within one CD of each other.
  int clique = 0;
  std::size_t last_end = 0;
  for (std::size_t a = 0; a < order.size(); ++a) {
    std::size_t b = a;
    while (b + 1 < order.size() && r[order[b + 1]] - r[order[a]] < cd) ++b;
    if (b > a && b > last_end) {
      const double y = -0.03 - 0.035 * clique++;
      gp << fmt::format("set arrow from {},{} to {},{} nohead lw 5 lc rgb '#cc0000'\n", r[order[a]] - 0.02, y,
                        r[order[b]] + 0.02, y);
      last_end = b;
    }
  }
  gp << "plot NaN";
  const std::string caption = fmt::format(
      "critical-difference diagram of {}: Friedman mean ranks over {} worlds (units: runs sharing a world seed), "
      "each distinct run counted once; algorithms joined by a red bar do not differ at alpha = 0.05 (Nemenyi CD = {:.3f})",
      metric_name(metric), ranks.blocks, cd);
  return {{stem, caption}, gp_terminals(stem, gp.str())};
}

struct ParamSetting {
  std::size_t variant = 0;
  std::map<std::string, double> params;
};

std::string value_text(double v) { return fmt::format("{:g}", v); }

// The distinct values of parameter `name` over the settings (each has it), ascending.
std::vector<double> values_of(const std::vector<ParamSetting>& settings, const std::string& name) {
  std::vector<double> v;
  for (const ParamSetting& st : settings) v.push_back(st.params.at(name));
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// Mean and 95% bootstrap interval of `metric` over a variant's runs (every condition).
stats::Interval variant_mean(const RunSet& s, std::size_t v, Metric metric) {
  std::vector<double> x;
  for (const RunRecord& r : s.runs) {
    if (r.variant == v) x.push_back(metric_value(r, metric));
  }
  if (x.empty()) return {std::nan(""), std::nan(""), std::nan("")};
  return stats::bootstrap_mean(x, 0.95, 2000, 1 + v);
}

// One facet's map: the grid of the first two swept parameters at one value of the others.
struct HeatMap {
  std::string algorithm;
  Metric metric = Metric::atpd;
  std::vector<std::string> swept;
  std::string facet;  // "beta=0.5 gamma=2", or empty
  std::string stem;
  std::vector<double> xs;  // the values of swept[0], ascending
  std::vector<double> ys;  // of swept[1], or {0} for a sweep of one parameter
  std::map<std::pair<std::size_t, std::size_t>, stats::Interval> cell;  // by (x index, y index)
  const ParamSetting* best = nullptr;
  stats::Interval best_value{INFINITY, 0.0, 0.0};
};

std::string heat_map_data(const HeatMap& h) {
  std::ostringstream data;
  data << fmt::format("# {} {}: mean {} over every run of a setting; columns: {} index, {} index, mean, 95% lo, hi{}\n",
                      h.algorithm, h.facet, metric_name(h.metric), h.swept[0], h.swept.size() > 1 ? h.swept[1] : "-",
                      h.facet.empty() ? "" : " (" + h.facet + ")");
  for (std::size_t i = 0; i < h.xs.size(); ++i) {
    for (std::size_t j = 0; j < h.ys.size(); ++j) {
      const auto it = h.cell.find({i, j});
      if (it == h.cell.end()) {
        data << fmt::format("{} {} NaN NaN NaN\n", i, j);
      } else {
        data << fmt::format("{} {} {} {} {}\n", i, j, it->second.estimate, it->second.lo, it->second.hi);
      }
    }
    data << "\n";
  }
  return data.str();
}

// The map's plot command, titled `title` (a gnuplot string).
std::string heat_map_plot(const HeatMap& h, const std::string& title) {
  std::string tics_x;
  for (std::size_t i = 0; i < h.xs.size(); ++i) tics_x += fmt::format("{}'{}' {}", i ? ", " : "", value_text(h.xs[i]), i);
  std::string tics_y;
  for (std::size_t j = 0; j < h.ys.size(); ++j) tics_y += fmt::format("{}'{}' {}", j ? ", " : "", value_text(h.ys[j]), j);
  if (h.swept.size() > 1) {
    return fmt::format(
        "set title {}\nset xlabel '{}'\nset ylabel '{}'\nset xtics ({})\nset ytics ({})\n"
        "set xrange [-0.5:{}]\nset yrange [-0.5:{}]\nset cblabel 'mean {} (distance units)'\n"
        "set palette defined (0 '#2c7bb6', 0.5 '#ffffbf', 1 '#d7191c')\nunset key\n"
        "plot '{}.dat' using 1:2:3 with image, '' using 1:2:(sprintf('%.1f', $3)) with labels font ',9', "
        "'+' using ({}):({}):('best') every ::0::0 with labels offset 0,1.1 font ',9'",
        title, h.swept[0], h.swept[1], tics_x, tics_y, static_cast<double>(h.xs.size()) - 0.5,
        static_cast<double>(h.ys.size()) - 0.5, metric_name(h.metric), h.stem,
        std::lower_bound(h.xs.begin(), h.xs.end(), h.best->params.at(h.swept[0])) - h.xs.begin(),
        std::lower_bound(h.ys.begin(), h.ys.end(), h.best->params.at(h.swept[1])) - h.ys.begin());
  }
  return fmt::format("set title {}\nset xlabel '{}'\nset ylabel 'mean {} (distance units)'\nset xtics ({})\n"
                     "set xrange [-0.5:{}]\nunset key\nset grid\nplot '{}.dat' using 1:3:4:5 with yerrorlines lw 2 pt 7",
                     title, h.swept[0], metric_name(h.metric), tics_x, static_cast<double>(h.xs.size()) - 0.5, h.stem);
}

// The map's figure: its data file written through `w`, its script and caption.
Figure heat_map_figure(const HeatMap& h, const FigureWriter& w) {
  w.write(h.stem + ".dat", heat_map_data(h));
  std::string best_text;
  for (const std::string& name : h.swept) {
    best_text += fmt::format("{}{}={}", best_text.empty() ? "" : " ", name, value_text(h.best->params.at(name)));
  }
  const std::string interval =
      fmt::format("{:.2f} [{:.2f}, {:.2f}]", h.best_value.estimate, h.best_value.lo, h.best_value.hi);
  // Two lines: gp_quoted's single quotes keep \n literal, so the title is double-quoted.
  std::string title = "\"";
  for (const char c : fmt::format("{}: mean {}{}", h.algorithm, metric_name(h.metric), h.facet.empty() ? "" : " at " + h.facet) +
                          "\n" + fmt::format("best {} = {}", best_text, interval)) {
    title += c == '\n' ? std::string("\\n") : c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
  }
  title += "\"";
  const std::string caption =
      fmt::format("sweep of {}: mean {} over every run of each setting ({}{}), 95% bootstrap intervals in {}.dat; "
                  "best: {}, {}",
                  h.algorithm, metric_name(h.metric), h.swept.size() > 1 ? h.swept[0] + " x " + h.swept[1] : h.swept[0],
                  h.facet.empty() ? "" : ", at " + h.facet, h.stem, best_text, interval);
  return {{h.stem, caption}, gp_terminals(h.stem, heat_map_plot(h, title))};
}

std::vector<Figure> heat_maps(const RunSet& s, const FigureWriter& w, const std::string& algorithm,
                              const std::vector<ParamSetting>& settings, const std::vector<std::string>& swept,
                              Metric metric) {
  std::vector<Figure> out;
  // Facets: the distinct values of the other swept parameters.
  std::map<std::vector<double>, std::vector<const ParamSetting*>> facets;
  for (const ParamSetting& st : settings) {
    std::vector<double> key;
    for (std::size_t i = 2; i < swept.size(); ++i) key.push_back(st.params.at(swept[i]));
    facets[key].push_back(&st);
  }
  const std::string m = metric == Metric::atpd ? "atpd" : "autd";
  std::size_t f = 0;
  for (const auto& [key, members] : facets) {
    HeatMap h;
    h.algorithm = algorithm;
    h.metric = metric;
    h.swept = swept;
    h.xs = values_of(settings, swept[0]);
    h.ys = swept.size() > 1 ? values_of(settings, swept[1]) : std::vector<double>{0.0};
    for (std::size_t i = 2; i < swept.size(); ++i) {
      h.facet += fmt::format("{}{}={}", h.facet.empty() ? "" : " ", swept[i], value_text(key[i - 2]));
    }
    h.stem = fmt::format("sweep_{}_{}{}", m, file_safe(algorithm), facets.size() > 1 ? fmt::format("_{}", ++f) : "");
    for (const ParamSetting* st : members) {
      const auto i = static_cast<std::size_t>(std::lower_bound(h.xs.begin(), h.xs.end(), st->params.at(swept[0])) - h.xs.begin());
      const std::size_t j = swept.size() > 1
          ? static_cast<std::size_t>(std::lower_bound(h.ys.begin(), h.ys.end(), st->params.at(swept[1])) - h.ys.begin())
          : 0;
      h.cell[{i, j}] = variant_mean(s, st->variant, metric);
      if (h.cell[{i, j}].estimate < h.best_value.estimate) {
        h.best_value = h.cell[{i, j}];
        h.best = st;
      }
    }
    if (h.best == nullptr) continue;
    out.push_back(heat_map_figure(h, w));
  }
  return out;
}

}  // namespace

std::vector<Figure> critical_difference_diagrams(const std::vector<RankTest>& ranks, const FigureWriter& w) {
  std::vector<Figure> out;
  for (const RankTest& t : ranks) {
    if (t.friedman.mean_ranks.size() >= 2) out.push_back(cd_diagram(t, w));
  }
  return out;
}

std::vector<Figure> sweep_heat_maps(const RunSet& s, sql::Database& db, const FigureWriter& w) {
  std::map<std::string, std::vector<ParamSetting>> by_algorithm;
  {
    std::map<std::size_t, ParamSetting> settings;
    std::map<std::size_t, std::string> algorithm;
    sql::Statement q(db, "SELECT variant, algorithm FROM variants ORDER BY variant");
    while (q.step()) algorithm[static_cast<std::size_t>(q.integer(0))] = q.text(1);
    sql::Statement p(db, "SELECT variant, name, value FROM variant_params ORDER BY variant, name");
    while (p.step()) {
      const auto v = static_cast<std::size_t>(p.integer(0));
      settings[v].variant = v;
      settings[v].params[p.text(1)] = p.real(2);
    }
    for (auto& [v, st] : settings) by_algorithm[algorithm[v]].push_back(std::move(st));
  }
  std::vector<Figure> out;
  for (const auto& [algorithm, settings] : by_algorithm) {
    if (settings.size() < 3) continue;
    // Swept: parameters every setting has, with more than one value; the two with the
    // most values span the map.
    std::vector<std::pair<std::size_t, std::string>> counted;
    for (const auto& entry : settings.front().params) {
      const std::string& name = entry.first;  // not a structured binding: clang 14 cannot capture one
      const bool everywhere = std::all_of(settings.begin(), settings.end(),
                                          [&](const ParamSetting& st) { return st.params.contains(name); });
      const std::size_t values = everywhere ? values_of(settings, name).size() : 0;
      if (values > 1) counted.emplace_back(values, name);
    }
    if (counted.empty()) continue;
    std::stable_sort(counted.begin(), counted.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<std::string> swept;
    for (const auto& [values, name] : counted) swept.push_back(name);
    for (const Metric m : {Metric::atpd, Metric::autd}) {
      for (Figure& f : heat_maps(s, w, algorithm, settings, swept, m)) out.push_back(std::move(f));
    }
  }
  return out;
}

}  // namespace swarmbench
