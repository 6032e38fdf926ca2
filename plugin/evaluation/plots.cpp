#include "plugin/evaluation/plots.h"

#include <cstdlib>
#include <fstream>

#include "common/errors.h"
#include "common/temp_files.h"

namespace ft {

namespace {

// Runs gnuplot on `script(dir)` (which writes its data files into dir and plots to `partial`); the PNG
// goes to a temporary name first, so a failed plot leaves nothing half-written.
template <class Script>
void Gnuplot(const std::filesystem::path& file, Script script) {
  const TempDir tmp("plot");
  const std::filesystem::path& dir = tmp.path();
  const std::filesystem::path partial = file.string() + ".partial.png";
  std::ofstream gp(dir / "plot.gp");
  gp << "set terminal pngcairo size 900,600 font 'sans,11' noenhanced\n"
     << "set output '" << partial.string() << "'\n" << script(dir);
  gp.close();
  const std::string cmd = "gnuplot " + (dir / "plot.gp").string() + " > " + (dir / "log").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::error_code ec;
  if (status != 0) {
    std::filesystem::remove(partial, ec);
    throw RuntimeFailure(file.string() + ": gnuplot failed (is gnuplot-nox installed?)");
  }
  std::filesystem::rename(partial, file, ec);
  if (ec) throw RuntimeFailure(file.string() + ": could not write the plot: " + ec.message());
}

std::string Labels(const std::string& title, const std::string& xlabel, const std::string& ylabel) {
  return "set title '" + title + "'\nset xlabel '" + xlabel + "'\nset ylabel '" + ylabel + "'\nset grid\n";
}

}  // namespace

void PlotLines(const std::filesystem::path& file, const std::string& title, const std::string& xlabel,
               const std::string& ylabel, const std::vector<PlotSeries>& series, bool equal_axes) {
  Gnuplot(file, [&](const std::filesystem::path& dir) {
    std::string plot = "plot ";
    for (size_t i = 0; i < series.size(); ++i) {
      const auto data = dir / ("s" + std::to_string(i) + ".dat");
      std::ofstream out(data);
      for (const auto& [x, y] : series[i].points) out << x << ' ' << y << '\n';
      plot += (i ? ", " : "") + std::string("'") + data.string() + "' with lines lw 2 title '" + series[i].name + "'";
    }
    return Labels(title, xlabel, ylabel) + "set key outside right\n" + (equal_axes ? "set size ratio -1\n" : "") + plot + "\n";
  });
}

void PlotBoxes(const std::filesystem::path& file, const std::string& title, const std::string& ylabel,
               const std::vector<BoxGroup>& groups) {
  Gnuplot(file, [&](const std::filesystem::path& dir) {
    std::string tics, plot;
    for (size_t i = 0; i < groups.size(); ++i) {
      tics += (i ? ", " : "") + std::string("'") + groups[i].name + "' " + std::to_string(i + 1);
      if (groups[i].values.empty()) continue;
      const auto data = dir / ("b" + std::to_string(i) + ".dat");
      std::ofstream out(data);
      for (double v : groups[i].values) out << v << '\n';
      plot += (plot.empty() ? "plot " : ", ") + std::string("'") + data.string() + "' using (" + std::to_string(i + 1) +
              "):1 with boxplot lc " + std::to_string(i + 1) + " notitle";
    }
    // Every group failed: an empty frame that says so, rather than no figure.
    if (plot.empty()) plot = "set label 'no completed runs' at graph 0.5, 0.5 center\nplot NaN notitle";
    return Labels(title, "", ylabel) + "set style fill solid 0.3 border -1\nset style boxplot outliers pointtype 7\n"
           "set style data boxplot\nset boxwidth 0.5\nset xtics (" + tics + ") rotate by -30\nset xrange [0.3:" +
           std::to_string(static_cast<double>(groups.size()) + 0.7) + "]\nset yrange [0:*]\n" + plot + "\n";
  });
}

}  // namespace ft
