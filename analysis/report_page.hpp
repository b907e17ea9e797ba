#pragma once
// The report's renderer: each experiment's page written as HTML (a section of
// DIR/index.html) and as Markdown (DIR/<name>/index.md) side by side, so that both hold
// the same things in one order, every table also as STEM.md, .csv and .tex beside the
// page; and the report's index, DIR/index.html (the style sheet, a table of contents,
// every page) and DIR/index.md. What a page shows is declared as PageSections
// (analysis/report.cpp); this file only renders them.
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/gnuplot.hpp"
#include "analysis/text_table.hpp"

namespace swarmbench {

// Every file the report writes, and its inputs (the databases), which none may replace.
struct ReportFiles {
  std::vector<std::string> files;
  std::vector<std::filesystem::path> inputs;

  // Writes `text` as `path`, whole or not at all (AtomicFile), and records it in `files`;
  // throws Error ("--output: ...") when `path` is an input.
  void write(const std::filesystem::path& path, const std::string& text);
};

// A table of the page: its file stem ("summary") and, when it has its own heading, title.
struct PageTable {
  std::string stem;
  std::string title;  // empty: no heading of its own
  TextTable table;
};

// Files written apart from the page (provenance.csv), under a heading with a sentence.
struct LinkedFiles {
  std::string id;
  std::string title;
  std::string text;
  std::vector<std::string> files;
};

// One section of a page, shown in this order: its tables, its linked files, its notes
// (a list of sentences), its figures (two to a row in HTML).
struct PageSection {
  std::string id;  // the anchor, after the experiment's name: "fig7-claims"
  std::string title;
  std::vector<PageTable> tables;
  std::vector<LinkedFiles> linked;
  std::vector<std::string> notes;
  std::vector<FigureFile> figures;
};

// One experiment's page; its files are written into `folder` (DIR/<name>).
class ExperimentPage {
 public:
  ExperimentPage(std::string name, const std::filesystem::path& folder, ReportFiles& files)
      : name_(std::move(name)), folder_(folder), files_(files) {}

  // The experiment's title and a paragraph under it.
  void title(const std::string& text);
  void paragraph(const std::string& text);
  // A section with its heading; each table also written as STEM.md, .csv and .tex.
  void section(const PageSection& s);

  // An entry of the table of contents: level 2 (the experiment), 3 or 4.
  struct Entry {
    int level;
    std::string anchor;
    std::string title;
  };
  const std::vector<Entry>& contents() const { return contents_; }
  std::string html() const { return html_.str(); }
  std::string markdown() const { return md_.str(); }

 private:
  void heading(const std::string& id, const std::string& text);
  void notes(const std::vector<std::string>& lines);
  void table(const PageTable& t);
  void figures(const std::vector<FigureFile>& figures);
  void links(const std::vector<std::string>& names);

  std::string name_;
  std::filesystem::path folder_;
  ReportFiles& files_;
  std::ostringstream html_;
  std::ostringstream md_;
  std::vector<Entry> contents_;
};

// DIR/index.md (a line per experiment, linking its page) and DIR/index.html (every
// page, under a table of contents), in the order the pages are added.
class ReportIndex {
 public:
  // `name`'s page, made from the database at `database`.
  void add(const std::string& name, const std::string& database, const ExperimentPage& page);
  std::string markdown() const;
  std::string html() const;

 private:
  std::ostringstream index_;
  std::ostringstream contents_;
  std::ostringstream sections_;
};

}  // namespace swarmbench
