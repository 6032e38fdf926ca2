#pragma once
// Exact conversion between a Cartesian vehicle state and Frenet coordinates relative to a reference point.
//
// Notation (SI units; angles in rad, counter-clockwise from +x):
//   Reference point at arc length s:  r = (x_r, y_r), heading theta_r, curvature kappa_r (> 0 turning left),
//                                      kappa_r' = d kappa_r / ds.
//   Cartesian state:  (x, y) position, theta heading, v speed (>= 0), a = dv/dt, kappa path curvature.
//   Frenet state:     s arc length of the matched point; l signed lateral offset, l > 0 to the LEFT of the
//                     reference (along the normal n_r = (-sin theta_r, cos theta_r));
//                     s_dot = ds/dt, s_ddot = d2s/dt2; l' = dl/ds, l'' = d2l/ds2;
//                     l_dot = dl/dt, l_ddot = d2l/dt2.
//   dtheta = theta - theta_r (heading error), wrapped to (-pi, pi].
//
// Relations used (exact, valid while 1 - kappa_r l > 0 and |dtheta| < pi/2, i.e. driving forward on the
// near side of the centre of curvature):
//   l       = (p - r) . n_r
//   s_dot   = v cos(dtheta) / (1 - kappa_r l)
//   l'      = (1 - kappa_r l) tan(dtheta)
//   l''     = -(kappa_r' l + kappa_r l') tan(dtheta)
//             + (1 - kappa_r l) / cos^2(dtheta) * (kappa (1 - kappa_r l) / cos(dtheta) - kappa_r)
//   s_ddot  = (a cos(dtheta) - s_dot^2 (l' dtheta' - (kappa_r' l + kappa_r l'))) / (1 - kappa_r l),
//             with dtheta' = d dtheta / ds = kappa (1 - kappa_r l) / cos(dtheta) - kappa_r
//   l_dot   = v sin(dtheta)                      (= l' s_dot)
//   l_ddot  = l'' s_dot^2 + l' s_ddot            (exact; a sin(dtheta) alone drops the curvature terms)
// (The paper's Eq. 1 writes s_dot = v / cos(dtheta) and divides l' by a distance; both are wrong.)

#include "plugin/geometry/reference_line.h"

namespace ft {

struct CartesianState {
  double x = 0.0, y = 0.0;  ///< m
  double theta = 0.0;       ///< rad
  double v = 0.0;           ///< m/s
  double a = 0.0;           ///< m/s^2
  double kappa = 0.0;       ///< 1/m
};

struct FrenetState {
  double s = 0.0, s_dot = 0.0, s_ddot = 0.0;      ///< m, m/s, m/s^2
  double l = 0.0, l_prime = 0.0, l_pprime = 0.0;  ///< m, -, 1/m
  double l_dot = 0.0, l_ddot = 0.0;               ///< m/s, m/s^2 (derived from the above)
  double dtheta = 0.0;                            ///< rad, heading error theta - theta_r
};

/// Angle wrapped to (-pi, pi].
double WrapAngle(double angle);

/// Frenet state of `c` relative to the matched reference point `ref` (ref.s becomes s).
/// @pre `ref` is the foot point of (c.x, c.y); 1 - kappa_r l > 0; |dtheta| < pi/2.
FrenetState ToFrenet(const ReferencePoint& ref, const CartesianState& c);

/// Cartesian state of `f` relative to `ref`, the reference point at f.s. l_dot, l_ddot and dtheta are ignored.
CartesianState ToCartesian(const ReferencePoint& ref, const FrenetState& f);

}  // namespace ft
