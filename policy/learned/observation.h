#pragma once
// Observations for the learned controllers, both built from the same TrackingState so the two variants
// see the same information and differ only in the frame:
//
// Frenet (21 values): l, l_dot, dtheta, kappa_r, kappa at 5 previewed distances (preview points 2, 4, 8,
//   12, 20), v, s_dot, current steering, previous steering and acceleration commands, leader gap
//   (capped at 100 m), leader relative speed (0 without a leader), v_ref - v, the steering one step ago
//   and the steering commands 2, 3 and 4 steps ago (so that the policy can tell how fast the actuator
//   answers; its lag and delay are not observed).
// Cartesian (28 values), the paper's non-Frenet variant: heading (cos, sin), velocity (vx, vy) and the
//   matched reference point and 5 preview points as offsets (dx, dy) from the rear axle, all in the
//   global frame; the reference heading there (cos, sin); the same steering, command, leader and speed
//   values. No Frenet error appears: the network must work it out.
// Values are in SI units; learning normalises them (running mean and variance).

#include <Eigen/Core>

#include "policy/control/tracking_state.h"

namespace ft {

enum class ObservationKind { kFrenet, kCartesian };

constexpr int kFrenetObservationSize = 21;
constexpr int kCartesianObservationSize = 28;

int ObservationSize(ObservationKind kind);
/// Writes the observation into `out` (resized when needed).
void BuildObservation(ObservationKind kind, const TrackingState& s, Eigen::VectorXd* out);
/// Finite bounds per value (SI units), wide enough that a running episode stays inside them (it ends
/// off road long before): for bounded observation spaces (the Python module's Box).
void ObservationBounds(ObservationKind kind, Eigen::VectorXd* low, Eigen::VectorXd* high);
/// The left-right mirror image of an observation, value by value: -1 where mirroring the road flips the
/// sign (lateral offset, heading error, curvatures, steering), +1 where it does not (speeds, gaps). Only
/// the Frenet observation has one (the Cartesian one is in the global frame): false for the Cartesian.
bool ObservationMirror(ObservationKind kind, Eigen::VectorXf* signs);

}  // namespace ft
