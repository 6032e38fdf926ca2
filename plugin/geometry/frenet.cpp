#include "plugin/geometry/frenet.h"

#include <cmath>
#include "common/math.h"

namespace ft {

double WrapAngle(double angle) {
  double a = std::fmod(angle + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

FrenetState ToFrenet(const ReferencePoint& ref, const CartesianState& c) {
  const double cos_r = std::cos(ref.theta), sin_r = std::sin(ref.theta);
  FrenetState f;
  f.s = ref.s;
  f.l = (c.y - ref.y) * cos_r - (c.x - ref.x) * sin_r;
  f.dtheta = WrapAngle(c.theta - ref.theta);
  const double cos_d = std::cos(f.dtheta), sin_d = std::sin(f.dtheta);
  const double tan_d = sin_d / cos_d;
  const double one_kl = 1.0 - ref.kappa * f.l;
  f.l_prime = one_kl * tan_d;
  const double kl_prime = ref.dkappa * f.l + ref.kappa * f.l_prime;  // d(kappa_r l)/ds
  const double dtheta_prime = c.kappa * one_kl / cos_d - ref.kappa;
  f.l_pprime = -kl_prime * tan_d + one_kl / (cos_d * cos_d) * dtheta_prime;
  f.s_dot = c.v * cos_d / one_kl;
  f.s_ddot = (c.a * cos_d - f.s_dot * f.s_dot * (f.l_prime * dtheta_prime - kl_prime)) / one_kl;
  f.l_dot = c.v * sin_d;
  f.l_ddot = f.l_pprime * f.s_dot * f.s_dot + f.l_prime * f.s_ddot;
  return f;
}

CartesianState ToCartesian(const ReferencePoint& ref, const FrenetState& f) {
  const double cos_r = std::cos(ref.theta), sin_r = std::sin(ref.theta);
  CartesianState c;
  c.x = ref.x - sin_r * f.l;
  c.y = ref.y + cos_r * f.l;
  const double one_kl = 1.0 - ref.kappa * f.l;
  const double dtheta = std::atan2(f.l_prime, one_kl);
  const double cos_d = std::cos(dtheta);
  const double tan_d = f.l_prime / one_kl;
  c.theta = WrapAngle(ref.theta + dtheta);
  const double kl_prime = ref.dkappa * f.l + ref.kappa * f.l_prime;
  // Invert the l'' relation for kappa.
  c.kappa = ((f.l_pprime + kl_prime * tan_d) * cos_d * cos_d / one_kl + ref.kappa) * cos_d / one_kl;
  const double l_dot = f.l_prime * f.s_dot;
  c.v = std::sqrt(one_kl * one_kl * f.s_dot * f.s_dot + l_dot * l_dot);
  const double dtheta_prime = c.kappa * one_kl / cos_d - ref.kappa;
  c.a = f.s_ddot * one_kl / cos_d + f.s_dot * f.s_dot / cos_d * (f.l_prime * dtheta_prime - kl_prime);
  return c;
}

}  // namespace ft
