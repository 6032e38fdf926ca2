#include "plugin/app/plots.h"

#include <cstdlib>
#include <fstream>

#include "policy/common/errors.h"

namespace ft {

void PlotLines(const std::filesystem::path& file, const std::string& title, const std::string& xlabel,
               const std::string& ylabel, const std::vector<PlotSeries>& series, bool equal_axes) {
  char dir_template[] = "/tmp/frenettrack-plot-XXXXXX";
  if (::mkdtemp(dir_template) == nullptr) throw RuntimeFailure("plots: could not create a temporary folder");
  const std::filesystem::path dir = dir_template;
  std::string plot = "plot ";
  for (size_t i = 0; i < series.size(); ++i) {
    const auto data = dir / ("s" + std::to_string(i) + ".dat");
    std::ofstream out(data);
    for (const auto& [x, y] : series[i].points) out << x << ' ' << y << '\n';
    plot += (i ? ", " : "") + std::string("'") + data.string() + "' with lines lw 2 title '" + series[i].name + "'";
  }
  // The PNG goes to a temporary name first: a failed plot leaves nothing half-written.
  const std::filesystem::path partial = file.string() + ".partial.png";
  std::ofstream gp(dir / "plot.gp");
  gp << "set terminal pngcairo size 900,600 font 'sans,11' noenhanced\n"
     << "set output '" << partial.string() << "'\n"
     << "set title '" << title << "'\nset xlabel '" << xlabel << "'\nset ylabel '" << ylabel << "'\n"
     << "set grid\nset key outside right\n" << (equal_axes ? "set size ratio -1\n" : "") << plot << "\n";
  gp.close();
  const std::string cmd = "gnuplot " + (dir / "plot.gp").string() + " > " + (dir / "log").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::error_code ec;
  if (status != 0) {
    std::filesystem::remove(partial, ec);
    std::filesystem::remove_all(dir, ec);
    throw RuntimeFailure(file.string() + ": gnuplot failed (is gnuplot-nox installed?)");
  }
  std::filesystem::rename(partial, file, ec);
  std::filesystem::remove_all(dir, ec);
  if (ec) throw RuntimeFailure(file.string() + ": could not write the plot: " + ec.message());
}

}  // namespace ft
