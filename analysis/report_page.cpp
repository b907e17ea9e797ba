#include "analysis/report_page.hpp"

#include <fmt/format.h>

#include "core/atomic_file.hpp"

namespace swarmbench {
namespace {

namespace fs = std::filesystem;

const char* const style =
    "body{font-family:sans-serif;margin:2em;max-width:90em}table{border-collapse:collapse;margin:1em 0;"
    "font-size:0.85em}caption{text-align:left;font-weight:bold;padding:0.3em 0}th,td{border:1px solid #bbb;"
    "padding:0.2em 0.5em}td.n{text-align:right;font-variant-numeric:tabular-nums}th{background:#eee}"
    ".figures{display:grid;grid-template-columns:repeat(2,minmax(0,1fr));gap:1.5em}figure{margin:0}"
    "img{max-width:100%;border:1px solid #ddd}p.files{font-size:0.85em;margin:0.2em 0 1.5em}"
    "nav li{margin:0.1em 0}iframe.viewer{width:100%;height:46em;border:1px solid #ddd;margin:1em 0}";

// The table written by one of TextTable's writers.
template <typename Writer>
std::string table_text(const TextTable& t, Writer writer) {
  std::ostringstream s;
  (t.*writer)(s);
  return s.str();
}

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

}  // namespace

void ReportFiles::write(const fs::path& path, const std::string& text) {
  AtomicFile f(path, "--output", inputs);
  f.stream() << text;
  f.commit();
  files.push_back(path.string());
}

void ExperimentPage::title(const std::string& text) {
  html_ << "<h2>" << html_escape(text) << "</h2>\n";
  md_ << "# " << text << "\n\n";
  contents_.push_back({2, name_, text});
}

void ExperimentPage::paragraph(const std::string& text) {
  html_ << "<p>" << html_escape(text) << "</p>\n";
  md_ << text << "\n\n";
}

void ExperimentPage::section(const PageSection& s) {
  html_ << "<section id=\"" << html_escape(name_ + "-" + s.id) << "\">\n<h3>" << html_escape(s.title) << "</h3>\n";
  md_ << "## " << s.title << "\n\n";
  contents_.push_back({3, name_ + "-" + s.id, s.title});
  for (const PageTable& t : s.tables) {
    if (!t.title.empty()) heading(t.stem, t.title);
    table(t);
  }
  for (const LinkedFiles& l : s.linked) {
    heading(l.id, l.title);
    paragraph(l.text);
    links(l.files);
  }
  notes(s.notes);
  if (!s.figures.empty()) figures(s.figures);
  html_ << "</section>\n";
}

void ExperimentPage::heading(const std::string& id, const std::string& text) {
  html_ << "<h4 id=\"" << html_escape(name_ + "-" + id) << "\">" << html_escape(text) << "</h4>\n";
  md_ << "### " << text << "\n\n";
  contents_.push_back({4, name_ + "-" + id, text});
}

void ExperimentPage::notes(const std::vector<std::string>& lines) {
  if (lines.empty()) return;
  html_ << "<ul class=\"notes\">\n";
  for (const std::string& l : lines) {
    html_ << "<li>" << html_escape(l) << "</li>\n";
    md_ << "- " << l << "\n";
  }
  html_ << "</ul>\n";
  md_ << "\n";
}

void ExperimentPage::table(const PageTable& t) {
  files_.write(folder_ / (t.stem + ".md"), table_text(t.table, &TextTable::write_markdown));
  files_.write(folder_ / (t.stem + ".csv"), table_text(t.table, &TextTable::write_csv));
  files_.write(folder_ / (t.stem + ".tex"), table_text(t.table, &TextTable::write_latex));
  html_ << table_text(t.table, &TextTable::write_html);
  md_ << table_text(t.table, &TextTable::write_markdown) << "\n";
  links({t.stem + ".md", t.stem + ".csv", t.stem + ".tex"});
}

// Each figure linked to every file of it that was written (the episode has its SVG and
// its viewer, .html).
void ExperimentPage::figures(const std::vector<FigureFile>& figures) {
  html_ << "<div class=\"figures\">\n";
  std::string viewers;  // below the figures, full width: a viewer plays its episodes side by side
  for (const FigureFile& f : figures) {
    std::vector<std::string> files;
    for (const char* ext : {".svg", ".png", ".dat", ".gp", ".html"}) {
      if (fs::is_regular_file(folder_ / (f.stem + ext))) files.push_back(f.stem + ext);
    }
    const Links l = file_links(name_, files);
    html_ << "<figure id=\"" << html_escape(name_ + "-figure-" + f.stem) << "\"><img src=\""
          << html_escape(name_ + "/" + f.stem) << ".svg\" alt=\"" << html_escape(f.caption) << "\"><figcaption>"
          << html_escape(f.caption) << l.html << "</figcaption></figure>\n";
    md_ << "![" << f.caption << "](" << f.stem << ".svg)\n\n" << f.caption << "; " << l.markdown << "\n";
    if (fs::is_regular_file(folder_ / (f.stem + ".html"))) {
      viewers += fmt::format("<iframe class=\"viewer\" src=\"{}\" title=\"{}\"></iframe>\n",
                             html_escape(name_ + "/" + f.stem + ".html"), html_escape("episode viewer: " + f.caption));
    }
  }
  html_ << "</div>\n" << viewers;
}

void ExperimentPage::links(const std::vector<std::string>& names) {
  const Links l = file_links(name_, names);
  html_ << l.html;
  md_ << l.markdown << "\n";
}

void ReportIndex::add(const std::string& name, const std::string& database, const ExperimentPage& page) {
  index_ << "- [" << name << "](" << name << "/index.md): " << database << "\n";
  sections_ << "<section id=\"" << html_escape(name) << "\" class=\"experiment\">\n" << page.html() << "</section>\n";
  for (const ExperimentPage::Entry& e : page.contents()) {
    contents_ << std::string(static_cast<std::size_t>(2 * (e.level - 2)), ' ') << "<li class=\"toc" << e.level
              << "\"><a href=\"#" << html_escape(e.anchor) << "\">" << html_escape(e.title) << "</a></li>\n";
  }
}

std::string ReportIndex::markdown() const { return "# swarmbench report\n\n" + index_.str(); }

std::string ReportIndex::html() const {
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>swarmbench report</title>\n"
       << "<style>" << style << " li.toc3{margin-left:1.5em}li.toc4{margin-left:3em}</style></head><body>\n"
       << "<h1>swarmbench report</h1>\n<nav id=\"contents\"><h2>Contents</h2>\n<ul>\n"
       << contents_.str() << "</ul>\n</nav>\n"
       << sections_.str() << "</body></html>\n";
  return html.str();
}

}  // namespace swarmbench
