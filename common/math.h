#pragma once
// Constants shared by every layer (C++17 has no std::numbers).

namespace ft {

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace ft
