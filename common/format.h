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

}  // namespace ft
