#pragma once
// A table of text cells written four ways: Markdown (the report's pages), CSV (for
// other tools; RFC 4180 quoting), LaTeX with booktabs rules (for papers) and HTML.
#include <ostream>
#include <string>
#include <vector>

namespace swarmbench {

struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as the header
  std::string caption;                         // LaTeX caption and Markdown lead line

  void write_markdown(std::ostream& out) const;
  void write_csv(std::ostream& out) const;
  void write_latex(std::ostream& out) const;
  // A <table> with its caption, cells escaped.
  void write_html(std::ostream& out) const;
};

// Text escaped for HTML (and SVG).
std::string html_escape(const std::string& s);
// A number for a table cell: fixed digits, or 3 significant ones; "-" when not finite.
std::string cell_fixed(double v, int digits = 2);
std::string cell_sci(double v);

// A CSV field, quoted when it must be (RFC 4180).
std::string csv_field(const std::string& s);

}  // namespace swarmbench
