#include "analysis/figures.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "analysis/statistics.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"

extern char** environ;

namespace swarmbench {
namespace {

namespace fs = std::filesystem;

struct Writer {
  const fs::path& dir;
  const std::vector<fs::path>& inputs;
  std::vector<std::string>& files;

  void write(const std::string& name, const std::string& text) const {
    AtomicFile f(dir / name, "--output", inputs);
    f.stream() << text;
    f.commit();
    files.push_back((dir / name).string());
  }
};

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// Runs `gnuplot script` in `dir`; the script writes NAME.svg and NAME.png there.
void run_gnuplot(const fs::path& dir, const std::string& script) {
  std::vector<std::string> args{"gnuplot", script};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc == ENOENT) throw Error("report: gnuplot not found; install Debian's gnuplot-nox (scripts/install-deps)");
  if (rc != 0) throw Error(fmt::format("report: cannot start gnuplot: {}", std::strerror(rc)));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw Error(fmt::format("report: gnuplot failed on {}", (dir / script).string()));
  }
}

// Plot clauses as one gnuplot command's continuation lines.
std::string joined(const std::vector<std::string>& plots) {
  std::string out;
  for (std::size_t i = 0; i < plots.size(); ++i) out += (i ? ", \\\n     " : "") + plots[i];
  return out;
}

// The terminals: one script draws the figure twice.
std::string terminals(const std::string& stem, const std::string& plot) {
  return fmt::format(
      "set terminal svg size 720,450 dynamic font 'sans,12' background '#ffffff'\nset output '{0}.svg'\n{1}\n"
      "set terminal pngcairo size 1080,675 font 'sans,13'\nset output '{0}.png'\nreplot\n",
      stem, plot);
}

std::string tpd_box(const RunSet& s, const Writer& w) {
  std::ostringstream data;
  data << "# algorithm TPD: one line per run\n";
  for (const RunRecord& r : s.runs) data << fmt::format("\"{}\" {}\n", s.variants[r.variant], r.tpd);
  w.write("tpd_box.dat", data.str());
  return terminals("tpd_box",
                   "set title 'TPD per run, by algorithm'\nset ylabel 'TPD (distance units)'\nset xlabel 'algorithm'\n"
                   "set style data boxplot\nset style boxplot sorted nooutliers\nset boxwidth 0.5\nset key off\n"
                   "set grid ytics\nplot 'tpd_box.dat' using (1):2:(0.5):1 lc rgb '#3465a4'");
}

std::string tpd_collisions(const RunSet& s, const Writer& w) {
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
                                quoted(s.variants[v])));
  }
  w.write("tpd_collisions.dat", data.str());
  std::string plot = "set title 'TPD against collisions, one point per run'\nset xlabel 'collisions per run (all kinds)'\n"
                     "set ylabel 'TPD (distance units)'\nset key outside right\nset grid\nplot ";
  plot += joined(plots);
  return terminals("tpd_collisions", plot);
}

// Mean of UTD(t) / UTD(0) per algorithm over its runs, with a 95% band (mean +- 1.96
// standard errors); a run that captured every goal counts 0 after its last step.
std::string utd_curves(const RunSet& s, sql::Database& db, const Writer& w) {
  std::map<long long, std::vector<double>> curves;  // task -> UTD(t) / UTD(0)
  {
    sql::Statement q(db, "SELECT task_id, t, utd FROM steps ORDER BY task_id, t");
    while (q.step()) curves[q.integer(0)].push_back(q.real(2));
  }
  for (auto& [task, c] : curves) {
    const double first = c.empty() ? 0.0 : c.front();
    for (double& u : c) u = first > 0.0 ? u / first : 0.0;
  }
  std::map<long long, std::size_t> variant_of;
  for (const RunRecord& r : s.runs) variant_of[r.task] = r.variant;
  std::size_t length = 0;
  for (const auto& [task, c] : curves) length = std::max(length, c.size());
  std::ostringstream data;
  data << "# per algorithm (blocks separated by two blank lines): t mean lo hi of UTD(t)/UTD(0)\n";
  std::vector<std::string> plots;
  for (std::size_t v = 0; v < s.variants.size(); ++v) {
    std::vector<double> sum(length, 0.0), squares(length, 0.0);
    double n = 0;
    for (const auto& [task, c] : curves) {
      const auto it = variant_of.find(task);
      if (it == variant_of.end() || it->second != v || c.empty()) continue;
      n += 1;
      for (std::size_t t = 0; t < length; ++t) {
        const double x = t < c.size() ? c[t] : 0.0;
        sum[t] += x;
        squares[t] += x * x;
      }
    }
    data << "# " << s.variants[v] << "\n";
    for (std::size_t t = 0; n > 0 && t < length; ++t) {
      const double mean = sum[t] / n;
      const double sd = n > 1 ? std::sqrt(std::max(0.0, (squares[t] - n * mean * mean) / (n - 1))) : 0.0;
      const double half = 1.96 * sd / std::sqrt(n);
      data << fmt::format("{} {} {} {}\n", t, mean, mean - half, mean + half);
    }
    data << "\n\n";
    plots.push_back(fmt::format("'utd.dat' index {0} using 1:3:4 with filledcurves fs transparent solid 0.2 noborder "
                                "lc {1} notitle, '' index {0} using 1:2 with lines lw 2 lc {1} title {2}",
                                v, v + 1, quoted(s.variants[v])));
  }
  w.write("utd.dat", data.str());
  std::string plot = "set title 'UTD(t) / UTD(0), mean over runs with a 95% band'\nset xlabel 't (steps)'\n"
                     "set ylabel 'UTD(t) / UTD(0)'\nset key top right\nset grid\nset yrange [0:*]\nplot ";
  plot += joined(plots);
  return terminals("utd", plot);
}

// Kaplan-Meier curves of the robots' capture times per algorithm, a robot never captured
// censored at its condition's horizon H.
std::string capture_curves(const RunSet& s, sql::Database& db, const Writer& w) {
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
    plots.push_back(fmt::format("'capture.dat' index {} using 1:2 with steps lw 2 title {}", v, quoted(s.variants[v])));
  }
  w.write("capture.dat", data.str());
  std::string plot = "set title 'Robots not yet captured (Kaplan-Meier, censored at H)'\nset xlabel 't (steps)'\n"
                     "set ylabel 'share of robots not captured'\nset key top right\nset grid\nset yrange [0:1]\nplot ";
  plot += joined(plots);
  return terminals("capture", plot);
}

}  // namespace

std::vector<FigureFile> draw_figures(const RunSet& s, sql::Database& db, const fs::path& dir,
                                     const std::vector<fs::path>& inputs, std::vector<std::string>& files) {
  const Writer w{dir, inputs, files};
  const std::vector<std::pair<FigureFile, std::string>> figures{
      {{"tpd_box", "TPD per run, by algorithm (box: quartiles; whiskers: 1.5 IQR)"}, tpd_box(s, w)},
      {{"tpd_collisions", "TPD against collisions, one point per run: the trade-off ATPD alone hides"},
       tpd_collisions(s, w)},
      {{"utd", "UTD(t) / UTD(0) per algorithm, mean over runs with a 95% band"}, utd_curves(s, db, w)},
      {{"capture", "capture times per algorithm: the share of robots not yet captured (Kaplan-Meier, censored at H)"},
       capture_curves(s, db, w)},
  };
  std::vector<FigureFile> out;
  for (const auto& [figure, script] : figures) {
    w.write(figure.stem + ".gp", script);
    run_gnuplot(dir, figure.stem + ".gp");
    files.push_back((dir / (figure.stem + ".svg")).string());
    files.push_back((dir / (figure.stem + ".png")).string());
    out.push_back(figure);
  }
  return out;
}

}  // namespace swarmbench
