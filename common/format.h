#pragma once
// The one number formatter of messages, files and tables.

#include <cstdio>
#include <string>

namespace ft {

/// `significant` digits, in the shorter of fixed and exponent form (printf's %g): 6 is what a stream
/// writes by default, 17 round-trips a double.
inline std::string Num(double v, int significant = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v);
  return buf;
}

/// `digits` after the point (the XML we write, fixed-width columns).
inline std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

/// A span of seconds as a person reads it: "42s", "3m05s", "1h12m".
inline std::string Duration(double s) {
  char buf[32];
  if (!(s < 1e9)) s = 1e9;
  if (s < 60) std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s) / 3600, (static_cast<int>(s) / 60) % 60);
  return buf;
}

}  // namespace ft
