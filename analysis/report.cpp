#include "analysis/report.hpp"

#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "analysis/claims.hpp"
#include "analysis/figures.hpp"
#include "analysis/report_publish.hpp"
#include "analysis/report_tables.hpp"
#include "analysis/text_table.hpp"
#include "analysis/verdict_tables.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "experiments/replay.hpp"
#include "experiments/store.hpp"

namespace swarmbench {
namespace {

namespace fs = std::filesystem;

struct Written {
  std::vector<std::string> files;
  std::vector<fs::path> inputs;  // the databases: never a target
};

void write_file(const fs::path& path, const std::string& text, Written& w) {
  AtomicFile f(path, "--output", w.inputs);
  f.stream() << text;
  f.commit();
  w.files.push_back(path.string());
}

template <typename Write>
std::string render(const TextTable& t, Write write) {
  std::ostringstream s;
  (t.*write)(s);
  return s.str();
}

// One database, read whole before anything is written.
struct Input {
  std::string path;
  sql::Database db;
  std::map<long long, StepCurve> curves;  // read once, for the runs' t50 and the figures
  RunSet runs;
};

const char* const style =
    "body{font-family:sans-serif;margin:2em;max-width:90em}table{border-collapse:collapse;margin:1em 0;"
    "font-size:0.85em}caption{text-align:left;font-weight:bold;padding:0.3em 0}th,td{border:1px solid #bbb;"
    "padding:0.2em 0.5em}td.n{text-align:right;font-variant-numeric:tabular-nums}th{background:#eee}"
    ".figures{display:grid;grid-template-columns:repeat(2,minmax(0,1fr));gap:1.5em}figure{margin:0}"
    "img{max-width:100%;border:1px solid #ddd}p.files{font-size:0.85em;margin:0.2em 0 1.5em}"
    "nav li{margin:0.1em 0}";

// A named table of the page: its file stem ("summary") and title.
struct PageTable {
  std::string stem;
  std::string title;
  TextTable table;
};

// The links of one set of files, as HTML (paths from DIR) and as Markdown (from the
// experiment's folder).
struct Links {
  std::string html;
  std::string markdown;
};
Links file_links(const std::string& folder, const std::vector<std::string>& names) {
  Links out{"<p class=\"files\">files:", "files:"};
  for (const std::string& n : names) {
    out.html += fmt::format(" <a href=\"{}\">{}</a>", html_escape(folder + "/" + n), html_escape(n));
    out.markdown += fmt::format(" [{0}]({0})", n);
  }
  out.html += "</p>\n";
  out.markdown += "\n";
  return out;
}

// One experiment's page, written as HTML (a section of DIR/index.html) and as Markdown
// (DIR/<name>/index.md) side by side, so that both hold the same things in one order.
class Page {
 public:
  Page(std::string name, const fs::path& folder, Written& w) : name_(std::move(name)), folder_(folder), w_(w) {}

  // The experiment's title (its <section> carries the anchor), a section of the page
  // with its heading, and a heading inside one; each in the table of contents.
  void title(const std::string& text) {
    html_ << "<h2>" << html_escape(text) << "</h2>\n";
    md_ << "# " << text << "\n\n";
    contents_.push_back({2, name_, text});
  }
  void open(const std::string& id, const std::string& text) {
    html_ << "<section id=\"" << html_escape(name_ + "-" + id) << "\">\n<h3>" << html_escape(text) << "</h3>\n";
    md_ << "## " << text << "\n\n";
    contents_.push_back({3, name_ + "-" + id, text});
  }
  void close() { html_ << "</section>\n"; }
  void heading(const std::string& id, const std::string& text) {
    html_ << "<h4 id=\"" << html_escape(name_ + "-" + id) << "\">" << html_escape(text) << "</h4>\n";
    md_ << "### " << text << "\n\n";
    contents_.push_back({4, name_ + "-" + id, text});
  }
  void paragraph(const std::string& text) {
    html_ << "<p>" << html_escape(text) << "</p>\n";
    md_ << text << "\n\n";
  }
  void notes(const std::vector<std::string>& lines) {
    if (lines.empty()) return;
    html_ << "<ul class=\"notes\">\n";
    for (const std::string& l : lines) {
      html_ << "<li>" << html_escape(l) << "</li>\n";
      md_ << "- " << l << "\n";
    }
    html_ << "</ul>\n";
    md_ << "\n";
  }
  // The table on the page, and as STEM.md, .csv and .tex beside it, linked.
  void table(const PageTable& t) {
    write_file(folder_ / (t.stem + ".md"), render(t.table, &TextTable::write_markdown), w_);
    write_file(folder_ / (t.stem + ".csv"), render(t.table, &TextTable::write_csv), w_);
    write_file(folder_ / (t.stem + ".tex"), render(t.table, &TextTable::write_latex), w_);
    html_ << render(t.table, &TextTable::write_html);
    md_ << render(t.table, &TextTable::write_markdown) << "\n";
    links({t.stem + ".md", t.stem + ".csv", t.stem + ".tex"});
  }
  // The figures, two to a row on the HTML page, each linked to every file of it that
  // was written (the episode has only its SVG).
  void figures(const std::vector<FigureFile>& figures) {
    html_ << "<div class=\"figures\">\n";
    for (const FigureFile& f : figures) {
      std::vector<std::string> files;
      for (const char* ext : {".svg", ".png", ".dat", ".gp"}) {
        if (fs::is_regular_file(folder_ / (f.stem + ext))) files.push_back(f.stem + ext);
      }
      const Links l = file_links(name_, files);
      html_ << "<figure id=\"" << html_escape(name_ + "-figure-" + f.stem) << "\"><img src=\""
            << html_escape(name_ + "/" + f.stem) << ".svg\" alt=\"" << html_escape(f.caption) << "\"><figcaption>"
            << html_escape(f.caption) << l.html << "</figcaption></figure>\n";
      md_ << "![" << f.caption << "](" << f.stem << ".svg)\n\n" << f.caption << "; " << l.markdown << "\n";
    }
    html_ << "</div>\n";
  }
  void links(const std::vector<std::string>& names) {
    const Links l = file_links(name_, names);
    html_ << l.html;
    md_ << l.markdown << "\n";
  }

  struct Entry {
    int level;
    std::string anchor;
    std::string title;
  };
  const std::vector<Entry>& contents() const { return contents_; }
  std::string html() const { return html_.str(); }
  std::string markdown() const { return md_.str(); }

 private:
  std::string name_;
  fs::path folder_;
  Written& w_;
  std::ostringstream html_;
  std::ostringstream md_;
  std::vector<Entry> contents_;
};

// The leaderboard's tables: "leaderboard" when there is one, else "leaderboard-1" .. "-N".
std::vector<PageTable> leaderboard_tables(const Leaderboard& board) {
  std::vector<PageTable> out;
  for (std::size_t i = 0; i < board.tables.size(); ++i) {
    const std::string stem = board.tables.size() == 1 ? "leaderboard" : fmt::format("leaderboard-{}", i + 1);
    out.push_back({stem, stem, board.tables[i]});
  }
  return out;
}

// Writes the whole report into `stage`; its warnings name the files as they will be in `dir`.
ReportSummary write_staged(std::vector<Input>& inputs, const fs::path& stage, const std::string& dir,
                           const VerdictSettings& settings, Written& w) {
  ReportSummary summary;
  std::map<std::string, int> seen;
  std::ostringstream index;
  std::ostringstream contents;
  std::ostringstream sections;
  index << "# swarmbench report\n\n";
  for (Input& in : inputs) {
    const RunSet& s = in.runs;
    const int copies = seen[s.experiment]++;
    const std::string name = copies == 0 ? s.experiment : fmt::format("{}-{}", s.experiment, copies + 1);
    const fs::path folder = stage / name;
    fs::create_directories(folder);
    const std::vector<FigureFile> figures = draw_figures(s, in.curves, in.db, folder, w.inputs, w.files,
                                                         summary.warnings);
    const std::size_t missing = s.tasks - s.runs.size() - s.failures.size();
    std::string from = fmt::format("From {}: {} of {} tasks stored, {} failed, {} not run yet; {} conditions, {} algorithms.",
                                   in.path, s.runs.size(), s.tasks, s.failures.size(), missing,
                                   s.conditions.size(), s.variants.size());
    if (!s.failures.empty() || missing > 0) {
      from += " Failed and missing tasks leave their (condition, run) blocks incomplete; every paired comparison, "
              "rank test and claim leaves those blocks out (failures lists the failed tasks).";
      summary.warnings.push_back(fmt::format("{}: {} of {} tasks failed and {} not run yet; see {}", s.experiment,
                                             s.failures.size(), s.tasks, missing, (fs::path(dir) / name / "failures.md").string()));
    }
    // Provenance (every run's parameters as JSON) is long: CSV only, linked from the page.
    write_file(folder / "provenance.csv", render(provenance_table(s, in.db), &TextTable::write_csv), w);

    Page page(name, folder, w);
    page.title(name);  // "fig7-2" for a second fig7: the contents tell them apart
    page.paragraph(from);
    // The answer first: which is best and how sure (the leaderboard), then the paper's claims.
    const Leaderboard board = leaderboard(s, settings);
    page.open("leaderboard", "Leaderboard");
    for (const PageTable& t : leaderboard_tables(board)) page.table(t);
    page.notes(board.notes);
    page.close();
    page.open("claims", "The paper's claims");
    page.table({"claims", "claims", claims_table(s, settings)});
    page.close();
    page.open("figures", "Figures");
    page.figures(figures);
    page.close();
    page.open("tables", "Tables");
    for (const PageTable& t : {PageTable{"summary", "Summary", summary_table(s)},
                               PageTable{"comparisons", "Pairwise comparisons", comparisons_table(s, settings)},
                               PageTable{"ranks", "Ranks", ranks_table(s, settings)},
                               PageTable{"failures", "Failed tasks", failures_table(s)}}) {
      page.heading(t.stem, t.title);
      page.table(t);
    }
    page.heading("provenance", "Provenance");
    page.paragraph("Every run's seeds, parameters, version, commit, compiler, host and finish time:");
    page.links({"provenance.csv"});
    page.close();
    write_file(folder / "index.md", page.markdown(), w);
    index << "- [" << name << "](" << name << "/index.md): " << in.path << "\n";
    sections << "<section id=\"" << html_escape(name) << "\" class=\"experiment\">\n" << page.html() << "</section>\n";
    for (const Page::Entry& e : page.contents()) {
      contents << std::string(static_cast<std::size_t>(2 * (e.level - 2)), ' ') << "<li class=\"toc" << e.level
               << "\"><a href=\"#" << html_escape(e.anchor) << "\">" << html_escape(e.title) << "</a></li>\n";
    }
  }
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>swarmbench report</title>\n"
       << "<style>" << style << " li.toc3{margin-left:1.5em}li.toc4{margin-left:3em}</style></head><body>\n"
       << "<h1>swarmbench report</h1>\n<nav id=\"contents\"><h2>Contents</h2>\n<ul>\n"
       << contents.str() << "</ul>\n</nav>\n"
       << sections.str() << "</body></html>\n";
  write_file(stage / "index.md", index.str(), w);
  write_file(stage / "index.html", html.str(), w);
  summary.files = std::move(w.files);
  return summary;
}

// What an inconclusive row could have detected: the smallest effect with 80% power.
std::string detectable(const ClaimResult& c) {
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
                      verdict_name(c.claim_verdict), c.verdict == Verdict::not_tested ? c.test : c.effect + detectable(c),
                      cell_sci(p_holm), c.note.empty() ? "-" : c.note});
  }
  out << fmt::format("{}: the paper's claims ({} runs; protocol section 7: alpha = {:g} two-sided, margin {:g} on the "
                     "median ratio, Holm over every claim row; tests, intervals and power: swarmbench report)\n\n",
                     s.experiment, s.runs.size(), settings.alpha, settings.margin);
  t.write_markdown(out);
}

ReportSummary write_report(const std::vector<std::string>& databases, const std::string& dir,
                           const VerdictSettings& settings) {
  validate(settings);
  if (databases.empty()) throw Error("report: no database given");
  // Everything is read first, so a bad database writes nothing.
  std::vector<Input> inputs;
  Written w;
  for (const std::string& path : databases) {
    for (const auto& f : database_files(path)) w.inputs.push_back(f);
    Input& in = inputs.emplace_back(Input{path, open_results(path), {}, {}});
    require_algorithms(in.db, "report");  // Figure 5 replays a run: never left out for want of a plugin
    in.curves = load_step_curves(in.db);
    in.runs = load_runs(in.db, in.curves);
  }
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) {
    throw Error(fmt::format("--output: cannot create {}: {}", dir, error ? error.message() : "not a directory"));
  }
  // The report is made in a hidden folder of DIR and moved into place whole
  // (report_publish.hpp), so a failure (gnuplot, a full disk, a file in the way) leaves
  // DIR as it was.
  std::string stage_name = (fs::path(dir) / ".swarmbench-report-XXXXXX").string();
  if (::mkdtemp(stage_name.data()) == nullptr) {
    throw Error(fmt::format("--output: cannot write in {}: {}", dir, std::strerror(errno)));
  }
  const fs::path stage = stage_name;
  try {
    ReportSummary summary = write_staged(inputs, stage, dir, settings, w);
    publish_staged(stage, dir, w.inputs);
    for (std::string& f : summary.files) f = (fs::path(dir) / fs::path(f).lexically_relative(stage)).string();
    fs::remove_all(stage, error);
    return summary;
  } catch (const fs::filesystem_error& e) {
    // A folder that cannot be made or read: the user's disk, not a bug.
    fs::remove_all(stage, error);
    throw Error(fmt::format("--output: cannot write {}: {}", e.path1().string(), e.code().message()));
  } catch (...) {
    fs::remove_all(stage, error);
    throw;
  }
}

}  // namespace swarmbench
