#pragma once
// `frenettrack identify`: the car the dynamic-model controllers assume (lqr_dynamic, mpc_dynamic), fitted
// by least squares to recordings (`run --record DIR`), and the CAR.json that `run/eval/tune --car` read.
//
// Output error, no differences taken: for each sample interval of each recording (trajectory.csv: rear-
// axle pose, speed, road-wheel angle), the heading turned and the rear axle's sideways travel across the
// interval's chord are compared with what the linear-tyre dynamic bicycle of policy/classic/dynamic_model.h
// predicts when driven by the recorded steering and speed from the recording's start (L from its
// scenario); Levenberg-Marquardt fits Cf/m, Cr/m, the centre of gravity's place and Iz/m, from a generic
// car. The mass itself does not show in the motion, only these ratios do, and they are all the
// controllers use, so `mass` (default 1500 kg)
// only scales the stiffnesses and the inertia written. Samples below 5 m/s or above 4 m/s^2 of lateral
// acceleration (where tyres leave their linear range) are left out.

#include <filesystem>
#include <string>
#include <vector>

#include "plugin/scenario/car_file.h"  // LoadCarFile, for the commands that take --car
#include "plugin/vehicle/vehicle_model.h"
#include "policy/control/tracking_state.h"

namespace ft {

struct IdentifyOptions {
  std::vector<std::string> recordings;
  std::string out;
  double mass = 1500.0;  ///< kg, assumed (see above)
};

struct CarFit {
  TyreParams car;
  long samples = 0;
  /// What is left of the intervals' heading turned (rad) and sideways travel (m), and the share of
  /// their spread the fit explains.
  double turn_rms = 0.0, turn_r2 = 0.0, side_rms = 0.0, side_r2 = 0.0;
};

/// Fits the car to the recordings. @throws InputError naming the recording when one cannot be read, has
/// too few usable samples, or shows no tyre slip (a kinematic-plant recording).
CarFit IdentifyCar(const std::vector<std::filesystem::path>& recordings, double mass);

/// A drive as a recording holds it: the state at the end of each step and the steering command sent at its
/// start, and the steering actuator it had.
struct Drive {
  std::string name;  ///< for errors
  std::vector<VehicleState> states;
  std::vector<double> commands;
  ActuatorParams actuator;
};

/// The same from drives of one car (`vehicle`: its wheelbase and steering limits).
CarFit FitCar(const std::vector<Drive>& drives, const VehicleParams& vehicle, double mass);

/// Writes `o.out` (atomically) and prints the fit. Returns the exit code.
int RunIdentify(const IdentifyOptions& o);

}  // namespace ft
