#include "policy/classic/mpc.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "policy/classic/dynamic_model.h"
#include "policy/classic/linear_model.h"
#include "policy/classic/qp_admm.h"

namespace ft {

namespace {

// Speed and position along the horizon: the shared longitudinal law towards the previewed speed cap
// (leaders aside). Feed-forward ff[k] acts during step k.
struct Horizon {
  std::vector<double> ff, speed, kappa;
};

Horizon HorizonProfile(const LocalReference& ref, double s0, double v, const VehicleParams& veh, int N, double dt) {
  Horizon hz;
  std::vector<double>& ff = hz.ff;
  std::vector<double>& speed = hz.speed;
  ff.resize(static_cast<size_t>(N) + 1);
  speed.resize(static_cast<size_t>(N) + 1);
  hz.kappa.resize(static_cast<size_t>(N) + 1);
  double sk = s0, vk = v;
  for (int k = 0; k <= N; ++k) {
    const LocalPoint p = ref.At(sk + 0.5 * vk * dt);
    ff[static_cast<size_t>(k)] = std::atan(veh.wheelbase * p.kappa);
    hz.kappa[static_cast<size_t>(k)] = p.kappa;
    speed[static_cast<size_t>(k)] = vk;
    TrackingState ahead;
    ahead.v = vk;
    ahead.v_ref = ref.VRefAt(sk);
    sk += vk * dt;
    vk = std::max(0.5, vk + LongitudinalAccel(ahead, veh, LongitudinalGains()) * dt);
  }
  return hz;
}

// The QP's cost 0.5 U' H U + g' U from the tracking errors over the horizon, by the condensed prediction
// x_k = M_k x0 + G_k U + h_k. x_k is the deviation from step k's equilibrium zstar[k] (input ustar[k]):
// step k's model moves it, and the change of equilibrium to the next step re-centres it.
void TrackingCost(const std::vector<LateralModel>& models, const std::vector<Eigen::VectorXd>& zstar,
                  const std::vector<double>& ustar, const Eigen::VectorXd& x0, const Eigen::MatrixXd& Q,
                  Eigen::MatrixXd* H_out, Eigen::VectorXd* g_out) {
  const Eigen::Index nx = x0.size();
  const int N = static_cast<int>(models.size());
  Eigen::MatrixXd& H = *H_out;
  Eigen::VectorXd& g = *g_out;
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(nx, nx), G = Eigen::MatrixXd::Zero(nx, N);
  Eigen::VectorXd h = Eigen::VectorXd::Zero(nx);
  for (int k = 0; k < N; ++k) {
    const LateralModel& m = models[static_cast<size_t>(k)];
    const size_t ku = static_cast<size_t>(k);
    // u~_k = u_k - ustar[k]: the input column takes U, the constant goes into h.
    Eigen::MatrixXd Gn = m.A * G;
    Gn.col(k) += m.B.col(0);
    Eigen::VectorXd hn = m.A * h - m.B.col(0) * ustar[ku];
    hn += zstar[ku] - zstar[ku + 1];
    M = m.A * M;
    G = Gn;
    h = hn;
    const Eigen::VectorXd offset = M * x0 + h;
    H += G.transpose() * Q * G;
    g += G.transpose() * Q * offset;
  }
}

}  // namespace

Mpc::Mpc(const ControllerConfig& config, const MpcGains& gains, ErrorModel model)
    : ClassicController(config), gains_(gains), model_(model) {}

void Mpc::Reset() {
  ClassicController::Reset();
  warm_.resize(0);
}

double Mpc::Steer(const TrackingState& state) {
  const VehicleParams& veh = config().vehicle;
  const double dt = state.dt;
  const double lag = gains_.model_actuator ? config().actuator.lag : 0.0;
  const double delay = gains_.model_actuator ? config().actuator.delay : 0.0;
  const int N = std::max(2, static_cast<int>(std::lround(gains_.horizon / dt)));
  const double v = std::max(state.v, 0.5);

  const bool dynamic = PlansDynamic(model_, config().car);
  const PredictedPose pose = dynamic ? PredictDynamic(state, delay) : Predict(state, delay);
  const LocalReference ref(state);
  const LocalErrors e0 = ref.Project(pose.x, pose.y, pose.theta, state.v * delay);

  const Horizon hz = HorizonProfile(ref, e0.ds, v, veh, N, dt);
  const bool steer_state = lag > 1e-6;
  // Kinematic: [l, dtheta(, delta~)] about the feed-forward; dynamic: [e, e2, vyr, r(, delta)] about the
  // steady turn, whose rates are left free in the cost.
  const int nx = (dynamic ? 4 : 2) + (steer_state ? 1 : 0);
  std::vector<Eigen::VectorXd> zstar(static_cast<size_t>(N) + 1, Eigen::VectorXd::Zero(nx));
  std::vector<double> ustar(static_cast<size_t>(N) + 1);
  std::vector<LateralModel> models;
  for (size_t k = 0; k <= static_cast<size_t>(N); ++k) {
    if (dynamic) {
      const SteadyTurn turn = DynamicSteadyTurn(hz.speed[k], hz.kappa[k], veh, config().car, steer_state);
      zstar[k] = turn.z;
      ustar[k] = turn.steer;
    } else {
      if (steer_state) zstar[k](2) = hz.ff[k];
      ustar[k] = hz.ff[k];
    }
    if (k == static_cast<size_t>(N)) break;
    models.push_back(dynamic ? DiscreteDynamicModel(hz.speed[k], veh, config().car, lag, dt)
                             : DiscreteLateralModel(hz.speed[k], veh.wheelbase, lag, hz.ff[k], dt));
  }
  Eigen::VectorXd x0(nx);
  if (dynamic) {
    x0 = DynamicState(e0, pose, steer_state);
  } else {
    x0(0) = e0.l;
    x0(1) = e0.dtheta;
    if (steer_state) x0(2) = pose.steer;
  }
  x0 -= zstar[0];

  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(nx, nx);
  Q(0, 0) = gains_.q_l;
  Q(1, 1) = gains_.q_heading;
  if (steer_state) Q(nx - 1, nx - 1) = gains_.q_steer;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(N, N);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(N);
  TrackingCost(models, zstar, ustar, x0, Q, &H, &g);
  // Rate and feed-forward terms; D U - e gives the command steps, e(0) = previous command.
  Eigen::MatrixXd D = Eigen::MatrixXd::Identity(N, N);
  for (int k = 1; k < N; ++k) D(k, k - 1) = -1.0;
  Eigen::VectorXd e = Eigen::VectorXd::Zero(N);
  e(0) = state.prev_steer_cmd;
  Eigen::VectorXd F(N);
  for (int k = 0; k < N; ++k) F(k) = ustar[static_cast<size_t>(k)];
  H += gains_.r_rate * D.transpose() * D + gains_.r_ff * Eigen::MatrixXd::Identity(N, N);
  g += -gains_.r_rate * D.transpose() * e - gains_.r_ff * F;

  Eigen::MatrixXd A(2 * N, N);
  A << Eigen::MatrixXd::Identity(N, N), D;
  Eigen::VectorXd lo(2 * N), hi(2 * N);
  const double step = veh.max_steer_rate * dt;
  lo << Eigen::VectorXd::Constant(N, -veh.max_steer), e - Eigen::VectorXd::Constant(N, step);
  hi << Eigen::VectorXd::Constant(N, veh.max_steer), e + Eigen::VectorXd::Constant(N, step);

  Eigen::VectorXd warm;
  if (warm_.size() == N) {
    warm.resize(N);
    warm.head(N - 1) = warm_.tail(N - 1);
    warm(N - 1) = warm_(N - 1);
  }
  const QpResult r = SolveQpAdmm(2.0 * H, 2.0 * g, A, lo, hi, warm);
  warm_ = r.z;
  return std::clamp(r.z(0), state.prev_steer_cmd - step, state.prev_steer_cmd + step);
}

}  // namespace ft
