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
  std::string stem;  // "tpd_box": tpd_box.{gp,dat,svg,png} (Figure 5, "episode", has only its SVG)
  std::string caption;
};

// A figure before it is drawn: its name and caption, and the gnuplot script.
struct Figure {
  FigureFile file;
  std::string script;
};

// Writes one experiment's figure files into `dir`.
struct FigureWriter {
  const std::filesystem::path& dir;
  const std::vector<std::filesystem::path>& inputs;  // never a target
  std::vector<std::string>& files;                   // every file written

  // Writes `text` as dir/name, whole or not at all (AtomicFile), and records it in
  // `files`; throws Error ("--output: ...") when that path is one of `inputs`.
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
// `label` made safe as part of a file name ("hbmo-tabu alpha=0.5" -> "hbmo-tabu_alpha_0.5").
std::string file_safe(const std::string& label);

}  // namespace swarmbench
