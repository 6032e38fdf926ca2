#include "plugin/evaluation/identify.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>
#include <cstdio>
#include <fstream>
#include <optional>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "common/math.h"
#include "plugin/evaluation/recording.h"
#include "plugin/evaluation/tune.h"
#include "plugin/scenario/scenario.h"
#include "policy/classic/dynamic_model.h"
#include "policy/control/steering_actuator.h"

namespace ft {
namespace {

constexpr double kMinSpeed = 5.0;     // m/s: the plant is kinematic below 3 m/s
constexpr double kMaxLatAccel = 4.0;  // m/s^2: a passenger car's tyres are linear below about this
constexpr double kMinSlip = 3e-4;     // rad, RMS: less is a car without tyre slip (the kinematic plant)
constexpr long kMinSamples = 50;

// The fitted quantities: Cf/m, Cr/m (N/rad per kg), lf (m), Iz/m (m^2).
struct Ratios {
  double cf, cr, lf, iz;
};

// The car of `mass` kg with these ratios.
TyreParams CarOf(const Ratios& p, double mass) {
  TyreParams car;
  car.mass = mass;
  car.cornering_front = p.cf * mass;
  car.cornering_rear = p.cr * mass;
  car.cg_to_front = p.lf;
  car.yaw_inertia = p.iz * mass;
  return car;
}

// What one sample interval [k, k+1] shows: the heading turned and the rear axle's sideways travel
// across its chord (no differences taken: both are integrals of the states the model predicts).
struct Interval {
  bool used = false;
  double turn = 0.0, side = 0.0;
};

// The first second of a drive is left out: the model starts it from a guess of the slip.
std::vector<Interval> Intervals(const std::vector<VehicleState>& st) {
  std::vector<Interval> out(st.size() > 0 ? st.size() - 1 : 0);
  for (size_t k = 0; k + 1 < st.size(); ++k) {
    if (st[k].t - st[0].t < 1.0) continue;
    const VehicleState &a = st[k], &b = st[k + 1];
    Interval& iv = out[k];
    iv.turn = std::remainder(b.theta - a.theta, 2 * kPi);
    const double mean = a.theta + 0.5 * iv.turn;
    iv.side = -std::sin(mean) * (b.x - a.x) + std::cos(mean) * (b.y - a.y);
    const double h = b.t - a.t;
    iv.used = std::min(a.v, b.v) >= kMinSpeed && std::abs(a.v * iv.turn / h) <= kMaxLatAccel;
  }
  return out;
}

// The linear-tyre yaw plane driven as the plant was: the recorded commands through the recording's
// actuator, speed linear between samples, RK4 in the plant's 5 ms steps, kinematic below 3 m/s. Per
// interval, the heading turned and the sideways travel across the chord, as Intervals measures them.
void Simulate(const Drive& drive, const Ratios& p, const VehicleParams& vehicle, std::vector<double>* turn,
              std::vector<double>* side) {
  const std::vector<VehicleState>& st = drive.states;
  const double L = vehicle.wheelbase;
  const TyreParams car = CarOf(p, 1.0);  // per kg: the ratios are all the motion shows
  turn->assign(st.size() > 0 ? st.size() - 1 : 0, 0.0);
  side->assign(turn->size(), 0.0);
  if (st.size() < 2) return;
  SteeringActuator actuator(drive.actuator, vehicle);
  actuator.Reset(st[0].steer);
  actuator.Command(st[0].t - (st[1].t - st[0].t), drive.commands[0]);
  double vyr = 0.0, r = st[0].v * std::tan(st[0].steer) / L;
  for (size_t k = 0; k + 1 < st.size(); ++k) {
    const VehicleState &a = st[k], &b = st[k + 1];
    actuator.Command(a.t, drive.commands[k + 1]);
    const double h = b.t - a.t;
    const int n = std::max(1, static_cast<int>(std::ceil(h / 0.005 - 1e-9)));
    const double dt = h / n;
    double th = 0.0, x = 0.0, y = 0.0;  // in the frame of the interval's start
    for (int i = 0; i < n; ++i) {
      const double delta = actuator.Advance(a.t + i * dt, dt);
      const double v = a.v + (i + 0.5) / n * (b.v - a.v);
      double vyr0, r0;
      if (v < kDynamicModelMinSpeed) {
        vyr = vyr0 = 0.0;
        r = r0 = v * std::tan(delta) / L;
      } else {
        vyr0 = vyr;
        r0 = r;
        const YawPlane yaw = DynamicYawPlane(v, vehicle, car);
        const Eigen::Matrix2d& F = yaw.F;
        const Eigen::Vector2d w(vyr, r), u = yaw.G * delta;
        const Eigen::Vector2d k1 = F * w + u, k2 = F * (w + 0.5 * dt * k1) + u, k3 = F * (w + 0.5 * dt * k2) + u,
                              k4 = F * (w + dt * k3) + u;
        const Eigen::Vector2d next = w + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        vyr = next(0);
        r = next(1);
      }
      // The pose with the step's mean rates (the plant's RK4 pose, to second order).
      const double vm = 0.5 * (vyr0 + vyr), rm = 0.5 * (r0 + r), mid = th + 0.5 * dt * rm;
      x += dt * (v * std::cos(mid) - vm * std::sin(mid));
      y += dt * (v * std::sin(mid) + vm * std::cos(mid));
      th += dt * rm;
    }
    const double mean = 0.5 * th;
    (*turn)[k] = th;
    (*side)[k] = -std::sin(mean) * x + std::cos(mean) * y;
  }
}

Eigen::VectorXd Residuals(const std::vector<Drive>& drives, const std::vector<std::vector<Interval>>& measured,
                          const Ratios& p, const VehicleParams& vehicle, double turn_scale, double side_scale) {
  std::vector<double> res;
  std::vector<double> turn, side;
  for (size_t d = 0; d < drives.size(); ++d) {
    Simulate(drives[d], p, vehicle, &turn, &side);
    for (size_t k = 0; k < turn.size(); ++k) {
      const Interval& iv = measured[d][k];
      if (!iv.used) continue;
      res.push_back((turn[k] - iv.turn) / turn_scale);
      res.push_back((side[k] - iv.side) / side_scale);
    }
  }
  return Eigen::Map<Eigen::VectorXd>(res.data(), static_cast<Eigen::Index>(res.size()));
}

// Positive parameters in logs, lf as a share of the wheelbase (logistic).
Ratios FromVector(const Eigen::Vector4d& x, double L) {
  return {std::exp(x(0)), std::exp(x(1)), L / (1.0 + std::exp(-x(2))), std::exp(x(3))};
}

}  // namespace

CarFit IdentifyCar(const std::vector<std::filesystem::path>& recordings, double mass) {
  std::vector<Drive> drives;
  std::optional<VehicleParams> vehicle;
  for (const std::filesystem::path& dir : recordings) {
    const Recording rec = LoadRecording(dir);
    const VehicleParams v = Scenario::Load(rec.info.scenario).ego.vehicle;
    if (vehicle && std::abs(v.wheelbase - vehicle->wheelbase) > 1e-9) {
      throw InputError(dir.string() + ": its scenario's car has a wheelbase of " + std::to_string(v.wheelbase) +
                       " m, the other recordings' " + std::to_string(vehicle->wheelbase) + " m: one car at a time");
    }
    vehicle = v;
    Drive d;
    d.name = dir.string();
    d.actuator = ActuatorParams{*rec.info.conditions.lag, *rec.info.conditions.delay};
    for (const RecordedStep& s : rec.steps) {
      d.states.push_back(s.state);
      d.commands.push_back(s.action_steer);
    }
    drives.push_back(std::move(d));
  }
  return FitCar(drives, vehicle.value_or(VehicleParams{}), mass);
}

CarFit FitCar(const std::vector<Drive>& drives, const VehicleParams& vehicle, double mass) {
  if (!(mass > 0.0)) throw InputError("--mass: expected a positive number of kg");
  const double L = vehicle.wheelbase;
  std::vector<std::vector<Interval>> measured;
  long samples = 0;
  double turn_ss = 0.0, side_ss = 0.0;
  for (size_t d = 0; d < drives.size(); ++d) {
    if (drives[d].commands.size() != drives[d].states.size()) {
      throw InputError(drives[d].name + ": a command for every state expected");
    }
    measured.push_back(Intervals(drives[d].states));
    long used = 0;
    double slip_ss = 0.0;
    for (size_t k = 0; k < measured[d].size(); ++k) {
      const Interval& iv = measured[d][k];
      if (!iv.used) continue;
      ++used;
      const VehicleState& a = drives[d].states[k];
      const double travel = a.v * (drives[d].states[k + 1].t - a.t);
      slip_ss += (iv.side / travel) * (iv.side / travel);
      turn_ss += iv.turn * iv.turn;
      side_ss += iv.side * iv.side;
    }
    if (used > 0 && std::sqrt(slip_ss / static_cast<double>(used)) < kMinSlip) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.1e", std::sqrt(slip_ss / static_cast<double>(used)));
      throw InputError(drives[d].name + ": no tyre slip (RMS slip angle " + buf + " rad over " + std::to_string(used) +
                       " intervals; a recording on the kinematic plant?): identify needs the dynamic plant or a real car");
    }
    samples += used;
  }
  if (samples < kMinSamples) {
    throw InputError("identify: " + std::to_string(samples) + " usable intervals in the recordings, expected at least " +
                     std::to_string(kMinSamples) + " (at least 5 m/s, under 4 m/s^2 of lateral acceleration)");
  }
  // Each kind of residual in units of its own spread, so that neither drowns the other.
  const double turn_scale = std::sqrt(turn_ss / static_cast<double>(samples)),
               side_scale = std::sqrt(side_ss / static_cast<double>(samples));
  // Levenberg-Marquardt from a generic car (not any particular one): Cf/m = Cr/m = 50 N/rad/kg, the
  // centre of gravity mid-wheelbase, radius of gyration half the wheelbase.
  Eigen::Vector4d x(std::log(50.0), std::log(50.0), 0.0, std::log(0.25 * L * L));
  Eigen::VectorXd res = Residuals(drives, measured, FromVector(x, L), vehicle, turn_scale, side_scale);
  double cost = res.squaredNorm(), lambda = 1e-3;
  bool converged = false;
  for (int it = 0; it < 100 && !converged; ++it) {
    Eigen::MatrixXd J(res.size(), 4);
    for (int i = 0; i < 4; ++i) {
      Eigen::Vector4d xp = x;
      xp(i) += 1e-6;
      J.col(i) = (Residuals(drives, measured, FromVector(xp, L), vehicle, turn_scale, side_scale) - res) / 1e-6;
    }
    const Eigen::Matrix4d JtJ = J.transpose() * J;
    const Eigen::Vector4d g = J.transpose() * res;
    bool improved = false;
    for (int tries = 0; tries < 20 && !improved; ++tries) {
      Eigen::Matrix4d A = JtJ;
      A.diagonal() *= 1.0 + lambda;
      const Eigen::Vector4d step = A.ldlt().solve(-g);
      const Eigen::Vector4d xn = x + step;
      const Eigen::VectorXd rn = Residuals(drives, measured, FromVector(xn, L), vehicle, turn_scale, side_scale);
      if (rn.squaredNorm() < cost) {
        const double gain = cost - rn.squaredNorm();
        x = xn;
        res = rn;
        cost = rn.squaredNorm();
        lambda = std::max(1e-9, lambda * 0.3);
        improved = true;
        converged = gain < 1e-12 * cost;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  CarFit fit;
  fit.samples = samples;
  // The fit's quality per kind: the RMS of what is left, and the share of the spread it explains.
  const Eigen::Index m = res.size() / 2;
  Eigen::VectorXd turn_res(m), side_res(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    turn_res(i) = res(2 * i) * turn_scale;
    side_res(i) = res(2 * i + 1) * side_scale;
  }
  fit.turn_rms = std::sqrt(turn_res.squaredNorm() / static_cast<double>(m));
  fit.turn_r2 = 1.0 - turn_res.squaredNorm() / turn_ss;
  fit.side_rms = std::sqrt(side_res.squaredNorm() / static_cast<double>(m));
  fit.side_r2 = 1.0 - side_res.squaredNorm() / side_ss;
  fit.car = CarOf(FromVector(x, L), mass);
  return fit;
}

int RunIdentify(const IdentifyOptions& o) {
  std::vector<std::filesystem::path> dirs(o.recordings.begin(), o.recordings.end());
  const CarFit fit = IdentifyCar(dirs, o.mass);
  const TyreParams& c = fit.car;
  nlohmann::json j = {{"car",
                       {{"mass", c.mass},
                        {"yaw_inertia", c.yaw_inertia},
                        {"cg_to_front", c.cg_to_front},
                        {"cornering_front", c.cornering_front},
                        {"cornering_rear", c.cornering_rear}}},
                      {"fit",
                       {{"samples", fit.samples},
                        {"turn_rms_rad", fit.turn_rms},
                        {"turn_r2", fit.turn_r2},
                        {"side_rms_m", fit.side_rms},
                        {"side_r2", fit.side_r2},
                        {"mass_assumed_kg", o.mass}}},
                      {"recordings", o.recordings}};
  WriteFileAtomic(o.out, j.dump(2) + "\n");
  std::printf("identify   %ld intervals from %zu recording(s); mass %.0f kg (assumed: the motion shows only ratios)\n",
              fit.samples, o.recordings.size(), c.mass);
  std::printf("car        cg to front axle %.3f m, yaw inertia %.0f kg m^2, cornering stiffness front %.0f N/rad, "
              "rear %.0f N/rad\n", c.cg_to_front, c.yaw_inertia, c.cornering_front, c.cornering_rear);
  std::printf("fit        per step, heading turned: rms residual %.2e rad (R^2 %.6f); sideways travel: "
              "%.2e m (R^2 %.6f)\n", fit.turn_rms, fit.turn_r2, fit.side_rms, fit.side_r2);
  return 0;
}


}  // namespace ft
