#pragma once
// A table of text cells written three ways: Markdown (the report's pages), CSV (for
// other tools; RFC 4180 quoting) and LaTeX with booktabs rules (for papers).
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
};

}  // namespace swarmbench
