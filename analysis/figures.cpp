#include "analysis/figures.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "analysis/comparison_figures.hpp"
#include "analysis/episode_html.hpp"
#include "analysis/episode_svg.hpp"
#include "analysis/paper_figures.hpp"
#include "analysis/statistics.hpp"
#include "core/error.hpp"
#include "experiments/replay.hpp"

namespace swarmbench {
namespace {

namespace fs = std::filesystem;

Figure tpd_box(const RunSet& s, const FigureWriter& w) {
  std::ostringstream data;
  data << "# algorithm index, TPD, algorithm: one line per run\n";
  std::vector<std::size_t> runs(s.variants.size(), 0);
  for (const RunRecord& r : s.runs) {
    data << fmt::format("{} {} \"{}\"\n", r.variant + 1, r.tpd, s.variants[r.variant]);
    ++runs[r.variant];
  }
  w.write("tpd_box.dat", data.str());
  // gnuplot draws no box of fewer than 3 values: then every run is a point.
  const bool boxes = *std::min_element(runs.begin(), runs.end()) >= 3;
  const std::string style = boxes ? "set style data boxplot\nset style boxplot sorted nooutliers\nset boxwidth 0.5\n"
                                    "plot 'tpd_box.dat' using (1):2:(0.5):3 lc rgb '#3465a4'"
                                  : "plot 'tpd_box.dat' using 1:2:xtic(3) with points pt 7 lc rgb '#3465a4'";
  return {{"tpd_box", boxes ? "TPD per run, by algorithm (box: quartiles; whiskers: 1.5 IQR)" : "TPD per run, by algorithm"},
          gp_terminals("tpd_box", fmt::format("set title 'TPD per run, by algorithm'\nset ylabel 'TPD (distance units)'\n"
                                              "set xlabel 'algorithm'\nset key off\nset xrange [0.5:{}]\nset grid ytics\n{}",
                                              static_cast<double>(s.variants.size()) + 0.5, style))};
}

Figure tpd_collisions(const RunSet& s, const FigureWriter& w) {
  std::ostringstream data;
  data << "# per algorithm (blocks separated by two blank lines): collisions TPD, one line per run\n";
  std::vector<std::string> plots;
  for (std::size_t v = 0; v < s.variants.size(); ++v) {
    data << "# " << s.variants[v] << "\n";
    for (const RunRecord& r : s.runs) {
      if (r.variant != v) continue;
      data << fmt::format("{} {}\n", r.box_blocked + r.box_swept + r.robot_collisions + r.wall, r.tpd);
    }
    data << "\n\n";
    plots.push_back(fmt::format("'tpd_collisions.dat' index {} using 1:2 with points pt 7 ps 0.5 title {}", v,
                                gp_quoted(s.variants[v])));
  }
  w.write("tpd_collisions.dat", data.str());
  std::string plot = fmt::format("set title 'TPD against collisions, one point per run'\nset xlabel 'collisions per run (all kinds)'\n"
                                 "set ylabel 'TPD (distance units)'\n{}\nset grid\nplot ",
                                 s.variants.size() > max_variants ? "set key off" : "set key outside right");
  plot += gp_joined(plots);
  return {{"tpd_collisions", "TPD against collisions, one point per run: the trade-off ATPD alone hides"},
          gp_terminals("tpd_collisions", plot)};
}

// Mean of UTD(t) / UTD(0) per algorithm over its runs, with a 95% band; a run that
// captured every goal counts 0 after its last step.
Figure utd_curves(const RunSet& s, const std::map<long long, StepCurve>& curves, const FigureWriter& w) {
  std::map<long long, std::vector<double>> normalised;
  for (const auto& [task, c] : curves) {
    std::vector<double>& u = normalised[task];
    const double first = c.utd.empty() ? 0.0 : c.utd.front();
    for (const double x : c.utd) u.push_back(first > 0.0 ? x / first : 0.0);
  }
  std::ostringstream data;
  data << "# per algorithm (blocks separated by two blank lines): t mean lo hi of UTD(t)/UTD(0)\n";
  std::vector<std::string> plots;
  for (std::size_t v = 0; v < s.variants.size(); ++v) {
    std::vector<const std::vector<double>*> of_variant;
    for (const RunRecord& r : s.runs) {
      const auto it = normalised.find(r.task);
      if (r.variant == v && it != normalised.end() && !it->second.empty()) of_variant.push_back(&it->second);
    }
    data << "# " << s.variants[v] << "\n";
    const std::vector<stats::BandPoint> band = stats::mean_band(of_variant, stats::AfterEnd::zero);
    for (std::size_t t = 0; t < band.size(); ++t) {
      data << fmt::format("{} {} {} {}\n", t, band[t].mean, band[t].lo, band[t].hi);
    }
    data << "\n\n";
    plots.push_back(fmt::format("'utd.dat' index {0} using 1:3:4 with filledcurves fs transparent solid 0.2 noborder "
                                "lc {1} notitle, '' index {0} using 1:2 with lines lw 2 lc {1} title {2}",
                                v, v + 1, gp_quoted(s.variants[v])));
  }
  w.write("utd.dat", data.str());
  std::string plot = "set title 'UTD(t) / UTD(0), mean over runs with a 95% band'\nset xlabel 't (steps)'\n"
                     "set ylabel 'UTD(t) / UTD(0)'\nset key top right\nset grid\nset yrange [0:*]\nplot ";
  plot += gp_joined(plots);
  return {{"utd", "UTD(t) / UTD(0) per algorithm, mean over runs with a 95% band"}, gp_terminals("utd", plot)};
}

// Kaplan-Meier curves of the robots' capture times per algorithm, a robot never captured
// censored at its condition's horizon H.
Figure capture_curves(const RunSet& s, sql::Database& db, const FigureWriter& w) {
  std::vector<std::vector<double>> times(s.variants.size());
  std::vector<std::vector<std::uint8_t>> seen(s.variants.size());
  sql::Statement q(db, "SELECT tasks.variant, robots.capture_step, conditions.horizon FROM robots "
                       "JOIN tasks USING (task_id) JOIN conditions USING (condition)");
  while (q.step()) {
    const auto v = static_cast<std::size_t>(q.integer(0));
    if (v >= times.size()) continue;
    const bool captured = q.kind(1) != sql::Statement::Kind::null;
    times[v].push_back(captured ? q.real(1) : q.real(2));
    seen[v].push_back(captured ? 1 : 0);
  }
  std::ostringstream data;
  data << "# per algorithm (blocks separated by two blank lines): t S(t), the share of robots not yet captured\n";
  std::vector<std::string> plots;
  for (std::size_t v = 0; v < s.variants.size(); ++v) {
    data << "# " << s.variants[v] << "\n0 1\n";
    for (const stats::SurvivalStep& step : stats::kaplan_meier(times[v], seen[v])) {
      data << fmt::format("{} {}\n", step.time, step.survival);
    }
    data << "\n\n";
    plots.push_back(fmt::format("'capture.dat' index {} using 1:2 with steps lw 2 title {}", v, gp_quoted(s.variants[v])));
  }
  w.write("capture.dat", data.str());
  std::string plot = "set title 'Robots not yet captured (Kaplan-Meier, censored at H)'\nset xlabel 't (steps)'\n"
                     "set ylabel 'share of robots not captured'\nset key top right\nset grid\nset yrange [0:1]\nplot ";
  plot += gp_joined(plots);
  return {{"capture", "capture times per algorithm: the share of robots not yet captured (Kaplan-Meier, censored at H)"},
          gp_terminals("capture", plot)};
}

// The viewer (episode.html) of the shown run's world: every algorithm's run of it (same
// condition and run), side by side; a run that does not replay bit for bit is left out.
void episode_viewer(const RunSet& s, sql::Database& db, const FigureWriter& w, const ReplayReport& shown,
                    const RunRecord& median, std::vector<std::string>& warnings) {
  std::vector<ReplayReport> others;
  for (const RunRecord& r : s.runs) {
    if (r.condition != median.condition || r.run != median.run || r.task == median.task) continue;
    try {
      ReplayReport rep = replay_task(db, static_cast<std::size_t>(r.task));
      if (rep.differing() == 0 && rep.result.recording) {
        others.push_back(std::move(rep));
        continue;
      }
    } catch (const Error&) {
    }
    warnings.push_back(fmt::format("{}: the episode viewer leaves out task {}: it does not replay here", s.experiment,
                                   r.task));
  }
  const auto view = [](const ReplayReport& r) {
    return EpisodeView{&*r.result.recording, &r.result.metrics, fmt::format("task {} ({})", r.task_id, r.label)};
  };
  std::vector<EpisodeView> views{view(shown)};
  for (const ReplayReport& r : others) views.push_back(view(r));
  std::ostringstream html;
  write_episode_html(views, fmt::format("{}: one world, every algorithm ({})", s.experiment, shown.label), html);
  w.write("episode.html", html.str());
}

// The paper's Figure 5, one episode's picture: hbmo-tabu's (or the first algorithm's)
// run of median TPD, replayed from the database's own spec (a task is a pure function
// of spec and id, and the replay is checked bit for bit against what was stored).
std::vector<FigureFile> episode_figure(const RunSet& s, sql::Database& db, const FigureWriter& w,
                                       std::vector<std::string>& warnings) {
  std::size_t shown = s.variant("hbmo-tabu");
  if (shown == s.variants.size()) shown = 0;
  std::vector<const RunRecord*> runs;
  for (const RunRecord& r : s.runs) {
    if (r.variant == shown) runs.push_back(&r);
  }
  if (runs.empty()) return {};
  std::sort(runs.begin(), runs.end(), [](const RunRecord* a, const RunRecord* b) {
    return a->tpd != b->tpd ? a->tpd < b->tpd : a->task < b->task;
  });
  const RunRecord& median = *runs[(runs.size() - 1) / 2];
  ReplayReport rep;
  try {
    rep = replay_task(db, static_cast<std::size_t>(median.task));
  } catch (const Error& e) {
    warnings.push_back(fmt::format("{}: Figure 5 left out: {}", s.experiment, e.what()));
    return {};
  }
  if (rep.differing() > 0 || !rep.result.recording) {
    warnings.push_back(fmt::format("{}: Figure 5 left out: task {} does not replay bit for bit here ({} values differ)",
                                   s.experiment, rep.task_id, rep.differing()));
    return {};
  }
  std::ostringstream svg;
  write_episode_svg(*rep.result.recording, rep.result.metrics,
                    fmt::format("Figure 5 of the paper: task {} ({})", rep.task_id, rep.label), svg);
  w.write("episode.svg", svg.str());
  episode_viewer(s, db, w, rep, median, warnings);
  return {{"episode", fmt::format("Figure 5 of the paper: one episode, {}'s run of median TPD (task {}: {}), "
                                  "replayed bit for bit from the database; boxes dashed where they started, robots' "
                                  "paths from squares, goals' tracks dashed, collisions as red crosses; "
                                  "the viewer plays it beside the other algorithms' runs of its world",
                                  s.variants[shown], rep.task_id, rep.label)}};
}

}  // namespace

std::vector<FigureFile> draw_figures(const RunSet& s, const std::map<long long, StepCurve>& curves,
                                     const std::vector<RankTest>& ranks, sql::Database& db, const fs::path& dir,
                                     const std::vector<fs::path>& inputs, std::vector<std::string>& files,
                                     std::vector<std::string>& warnings) {
  const FigureWriter w{dir, inputs, files};
  std::vector<Figure> figures{tpd_box(s, w), tpd_collisions(s, w), utd_curves(s, curves, w), capture_curves(s, db, w)};
  for (Figure& f : paper_figures(s, curves, w)) figures.push_back(std::move(f));
  for (Figure& f : critical_difference_diagrams(ranks, w)) figures.push_back(std::move(f));
  for (Figure& f : sweep_heat_maps(s, db, w)) figures.push_back(std::move(f));
  std::vector<FigureFile> out = episode_figure(s, db, w, warnings);
  for (const Figure& f : figures) {
    w.draw(f);
    out.push_back(f.file);
  }
  return out;
}

}  // namespace swarmbench
