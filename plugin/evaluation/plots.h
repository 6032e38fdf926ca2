#pragma once
// PNG figures with gnuplot (pngcairo): the tracked path against the reference, the lateral error along
// s (the paper's Fig. 4), training curves from log.csv files (its Fig. 3), and box plots of eval's runs.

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

struct BoxGroup {
  std::string name;
  std::vector<double> values;  ///< may be empty (every run failed): the group keeps its place, unboxed
};

/// Writes `file` (PNG) with one box (quartiles, whiskers to 1.5 IQR, outliers as points) per group.
void PlotBoxes(const std::filesystem::path& file, const std::string& title, const std::string& ylabel,
               const std::vector<BoxGroup>& groups);

}  // namespace ft
