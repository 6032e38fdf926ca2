#pragma once
// Curves defined by a curvature profile (piecewise linear curvature in s: straights, arcs, clothoids),
// integrated into densely sampled polylines. They are the test and benchmark paths: their exact heading
// and curvature are known at every sample.

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace ft {

/// One piece of a profile: curvature goes linearly from k0 to k1 (1/m) over `length` (m).
struct CurvaturePiece {
  double length = 0.0;
  double k0 = 0.0, k1 = 0.0;
};

struct CurveSample {
  double s = 0.0;
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double theta = 0.0;
  double kappa = 0.0;
};

/// A turn by `angle` rad (sign = direction, > 0 left) at radius `radius` (m), entered and left by clothoids
/// of `transition` m each.
std::vector<CurvaturePiece> Turn(double radius, double angle, double transition);

/// Integrates a profile from (x0, y0, theta0), returning samples every `spacing` m (ends included).
std::vector<CurveSample> IntegrateProfile(const std::vector<CurvaturePiece>& pieces, double spacing,
                                          Eigen::Vector2d start = Eigen::Vector2d::Zero(), double theta0 = 0.0);

/// Just the points of the samples.
std::vector<Eigen::Vector2d> Points(const std::vector<CurveSample>& samples);

/// Built-in paths: "clothoid_road" (R = 50/30/25 m arcs and S-bends with clothoid transitions, ~1 km),
/// "tight_course" (R = 8 m turns and a hairpin), "hairpin" (two legs 12 m apart joined by R = 6 m).
std::vector<CurvaturePiece> BuiltinProfile(const std::string& name);
const std::vector<std::string>& BuiltinProfileNames();

/// A winding road of at least `length` m, curvature within +-1/30 1/m, from a seeded random sequence.
std::vector<CurvaturePiece> RandomRoad(double length, std::uint64_t seed);

}  // namespace ft
