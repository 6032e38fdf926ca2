#pragma once
// PNG figures with gnuplot (pngcairo): the tracked path against the reference, the lateral error along
// s (the paper's Fig. 4), and training curves from log.csv files (its Fig. 3).

#include <filesystem>
#include <string>
#include <vector>

namespace ft {

struct PlotSeries {
  std::string name;
  std::vector<std::pair<double, double>> points;
};

/// Writes `file` (PNG, 900 x 600) with one line per series. @throws RuntimeFailure when gnuplot fails.
void PlotLines(const std::filesystem::path& file, const std::string& title, const std::string& xlabel,
               const std::string& ylabel, const std::vector<PlotSeries>& series, bool equal_axes = false);

}  // namespace ft
