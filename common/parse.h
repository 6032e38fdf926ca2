#pragma once
// Text -> number: strict parsing for input files (the whole string must be a finite number). The other
// way is common/format.h.

#include <cmath>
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

}  // namespace ft
