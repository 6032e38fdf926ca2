#pragma once
// `frenettrack frenet`: converts CSV points between Cartesian and the Frenet frame of a scenario's ego route.

#include <filesystem>
#include <istream>
#include <memory>
#include <string>

#include "plugin/geometry/path_matcher.h"
#include "plugin/geometry/reference_line.h"

namespace ft {

/// Forward: columns x,y[,heading,v,a] -> s,l,s_dot,l_dot,l_prime,dtheta,kappa_r.
/// Inverse: columns s,l[,l_prime] -> x,y,heading. A header row is optional on input and always written.
/// Unknown values (e.g. s_dot without v) are written as nan. Rows are matched in order, warm-started.
/// @throws InputError naming the file, line and column of bad input; the output is written atomically.
/// Returns the number of rows converted.
/// The scenario's ego route as a reference line with its matcher (built once, used for many rows).
struct FrenetCsvReference {
  /// @throws InputError for a bad scenario or one without an explicit ego.route.
  explicit FrenetCsvReference(const std::filesystem::path& scenario);
  ~FrenetCsvReference();
  ReferenceLine line;
  std::unique_ptr<PathMatcher> matcher;
};

/// The conversion itself: CSV rows from `in` to the output text (header included).
/// @throws InputError naming `input_name`, the line and the column of bad input.
std::string ConvertFrenetRows(const FrenetCsvReference& reference, std::istream& in, const std::string& input_name,
                              bool inverse, long* converted);

long ConvertFrenetCsv(const std::filesystem::path& scenario, const std::filesystem::path& input,
                      const std::filesystem::path& output, bool inverse);

}  // namespace ft
