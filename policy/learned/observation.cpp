#include "policy/learned/observation.h"

#include <algorithm>
#include <cmath>
#include <vector>
#include "common/math.h"

namespace ft {
namespace {

constexpr int kPreviewPick[5] = {2, 4, 8, 12, 20};
constexpr int kCommonSize = 10;

void Common(const TrackingState& s, double* out) {
  const bool leader = std::isfinite(s.leader_gap);
  out[0] = s.steer;
  out[1] = s.prev_steer_cmd;
  out[2] = s.prev_accel_cmd;
  out[3] = leader ? std::min(s.leader_gap, 100.0) : 100.0;
  out[4] = leader ? s.v - s.leader_speed : 0.0;
  out[5] = s.v_ref - s.v;
  out[6] = s.prev_steer;
  for (int i = 0; i < 3; ++i) out[7 + i] = s.older_steer_cmds[static_cast<size_t>(i)];
}

}  // namespace

int ObservationSize(ObservationKind kind) {
  return kind == ObservationKind::kFrenet ? kFrenetObservationSize : kCartesianObservationSize;
}

void BuildObservation(ObservationKind kind, const TrackingState& s, Eigen::VectorXd* out) {
  out->resize(ObservationSize(kind));
  double* o = out->data();
  if (kind == ObservationKind::kFrenet) {
    o[0] = s.l;
    o[1] = s.l_dot;
    o[2] = s.dtheta;
    o[3] = s.kappa_r;
    for (int i = 0; i < 5; ++i) o[4 + i] = s.preview[static_cast<size_t>(kPreviewPick[i])].kappa;
    o[9] = s.v;
    o[10] = s.s_dot;
    Common(s, o + 11);
    return;
  }
  const double c = std::cos(s.theta), sn = std::sin(s.theta);
  o[0] = c;
  o[1] = sn;
  o[2] = s.v * c;
  o[3] = s.v * sn;
  // Preview points are in the vehicle frame: rotate them into the global frame.
  const auto global = [&](const PreviewPoint& p, double* dst) {
    dst[0] = c * p.x - sn * p.y;
    dst[1] = sn * p.x + c * p.y;
  };
  global(s.preview[0], o + 4);
  const double ref_heading = s.theta + s.preview[0].heading;
  o[6] = std::cos(ref_heading);
  o[7] = std::sin(ref_heading);
  for (int i = 0; i < 5; ++i) global(s.preview[static_cast<size_t>(kPreviewPick[i])], o + 8 + 2 * i);
  Common(s, o + 18);
}

void ObservationBounds(ObservationKind kind, Eigen::VectorXd* low, Eigen::VectorXd* high) {
  // steer, previous steer and accel commands, leader gap, closing speed, v_ref - v, previous steer, older
  // steer commands.
  const double common[kCommonSize] = {kPi / 2, kPi / 2, 20.0, 100.0, 100.0, 100.0, kPi / 2, kPi / 2, kPi / 2, kPi / 2};
  std::vector<double> h;
  if (kind == ObservationKind::kFrenet) {
    h = {20.0, 60.0, kPi, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 100.0, 100.0};  // l, l_dot, dtheta, kappas, v, s_dot
  } else {
    h = {1.0, 1.0, 100.0, 100.0, 500.0, 500.0, 1.0, 1.0};  // heading, velocity, matched point, its heading
    for (int i = 0; i < 10; ++i) h.push_back(500.0);         // preview offsets
  }
  h.insert(h.end(), common, common + kCommonSize);
  *high = Eigen::Map<const Eigen::VectorXd>(h.data(), static_cast<Eigen::Index>(h.size()));
  *low = -*high;
  (*low)(static_cast<Eigen::Index>(h.size()) - kCommonSize + 3) = 0.0;  // the leader gap
}

bool ObservationMirror(ObservationKind kind, Eigen::VectorXf* signs) {
  if (kind != ObservationKind::kFrenet) return false;
  signs->setOnes(kFrenetObservationSize);
  for (int i = 0; i < 9; ++i) (*signs)(i) = -1.0f;  // l, l_dot, dtheta, kappa_r, the 5 previewed kappas
  (*signs)(11) = (*signs)(12) = -1.0f;                // steering and the previous steering command
  for (int i = 17; i < 21; ++i) (*signs)(i) = -1.0f;  // the previous steering and the older commands
  return true;
}

}  // namespace ft
