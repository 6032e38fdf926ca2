#pragma once
// `frenettrack frenet`: converts CSV points between Cartesian and the Frenet frame of a scenario's ego route.

#include <filesystem>

namespace ft {

/// Forward: columns x,y[,heading,v,a] -> s,l,s_dot,l_dot,l_prime,dtheta,kappa_r.
/// Inverse: columns s,l[,l_prime] -> x,y,heading. A header row is optional on input and always written.
/// Unknown values (e.g. s_dot without v) are written as nan. Rows are matched in order, warm-started.
/// @throws InputError naming the file, line and column of bad input; the output is written atomically.
/// Returns the number of rows converted.
long ConvertFrenetCsv(const std::filesystem::path& scenario, const std::filesystem::path& input,
                      const std::filesystem::path& output, bool inverse);

}  // namespace ft
