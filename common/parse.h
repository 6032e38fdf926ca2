#pragma once
// Number <-> text: strict parsing for input files (the whole string must be a finite number), and the
// fixed-point form used in messages and the XML we write.

#include <cmath>
#include <cstdio>
#include <string>

namespace ft {

inline bool ParseFinite(const std::string& text, double* out) {
  try {
    size_t used = 0;
    *out = std::stod(text, &used);
    return used == text.size() && std::isfinite(*out);
  } catch (const std::exception&) {
    return false;
  }
}

inline std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace ft
