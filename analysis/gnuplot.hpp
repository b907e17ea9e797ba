#pragma once
// What every report figure shares: its files written whole (AtomicFile) beside each
// other, and gnuplot (Debian's gnuplot-nox) run on a script that draws the figure as
// SVG and PNG from a data file, so that a user can restyle it and redraw it with
// `gnuplot NAME.gp`.
#include <filesystem>
#include <string>
#include <vector>

namespace swarmbench {

struct FigureFile {
  std::string stem;  // "tpd_box": tpd_box.{gp,dat,svg,png}
  std::string caption;
};

// A figure before it is drawn: its name and caption, and the gnuplot script.
struct Figure {
  FigureFile file;
  std::string script;
};

struct FigureWriter {
  const std::filesystem::path& dir;
  const std::vector<std::filesystem::path>& inputs;  // never a target
  std::vector<std::string>& files;                   // every file written

  void write(const std::string& name, const std::string& text) const;
  // Writes the figure's script, runs gnuplot on it, and records the SVG and PNG.
  // Throws Error when gnuplot is missing or fails, naming the script.
  void draw(const Figure& figure) const;
};

std::string gp_quoted(const std::string& s);  // a gnuplot single-quoted string
// Plot clauses as one `plot` command's continuation lines.
std::string gp_joined(const std::vector<std::string>& plots);
// A script that draws `plot` as STEM.svg and again as STEM.png.
std::string gp_terminals(const std::string& stem, const std::string& plot);
// Per t, the mean over curves of unequal length with a 95% band (mean +- 1.96 standard
// errors). A curve that ended counts `after_end` after it: 0 (a run whose goals were all
// captured has UTD 0 from then on) or its last value (time no longer grows).
struct BandPoint {
  double mean = 0.0;
  double lo = 0.0;
  double hi = 0.0;
};
// The mean of n > 0 values from their sum and sum of squares, with that band.
BandPoint mean_interval(double sum, double squares, double n);
enum class AfterEnd { zero, last };
std::vector<BandPoint> mean_band(const std::vector<const std::vector<double>*>& curves, AfterEnd after_end);

// `label` made safe as part of a file name ("hbmo-tabu alpha=0.5" -> "hbmo-tabu_alpha_0.5").
std::string file_safe(const std::string& label);

}  // namespace swarmbench
