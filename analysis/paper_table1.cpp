#include "analysis/paper_table1.hpp"

#include <sstream>
#include <stdexcept>
#include <string>

#include "core/embedded.hpp"

namespace swarmbench {

const std::vector<EmbeddedFile>& paper_data();

const std::vector<PaperRow>& paper_table1() {
  static const std::vector<PaperRow> rows = [] {
    std::vector<PaperRow> out;
    for (const EmbeddedFile& f : paper_data()) {
      if (f.name != "table1") continue;
      std::istringstream in{std::string(f.text)};
      std::string line;
      std::getline(in, line);  // header
      while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::istringstream cells(line);
        std::string c;
        std::vector<double> v;
        while (std::getline(cells, c, ',')) v.push_back(std::stod(c));
        if (v.size() != 9) throw std::logic_error("analysis/data/table1.csv: expected 9 columns");
        out.push_back({static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]),
                       {v[3], v[4], v[5]}, {v[6], v[7], v[8]}});
      }
    }
    if (out.size() != 25) throw std::logic_error("analysis/data/table1.csv: expected 25 problems");
    return out;
  }();
  return rows;
}

}  // namespace swarmbench
