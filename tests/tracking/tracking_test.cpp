// Metrics arithmetic and the curvature speed cap.
#include <gtest/gtest.h>

#include "plugin/tracking/reward.h"

#include <cmath>
#include <random>

#include "plugin/geometry/curves.h"
#include "plugin/tracking/metrics.h"
#include "plugin/tracking/speed_profile.h"

namespace ft {
namespace {

TEST(Metrics, KnownSequence) {
  MetricsAccumulator acc;
  // l = 1..20 (cm), steer ramps by 0.01 rad per 0.1 s step, lat accel by 0.2 per step.
  for (int i = 1; i <= 20; ++i) {
    acc.Add(0.01 * i, 0.001 * i, 0.0, 0.01 * i, 10.0, 0.2 * i, i % 5 == 0, 0.1);
  }
  Metrics m;
  acc.Finish(&m);
  double sum2 = 0;
  for (int i = 1; i <= 20; ++i) sum2 += 1e-4 * i * i;
  EXPECT_EQ(m.steps, 20);
  EXPECT_EQ(m.off_lane_steps, 4);
  EXPECT_NEAR(m.lateral_rmse_m, std::sqrt(sum2 / 20), 1e-12);
  EXPECT_NEAR(m.lateral_max_m, 0.20, 1e-12);
  EXPECT_NEAR(m.lateral_p95_m, 0.19, 1e-12);  // the 19th of 20 sorted values
  EXPECT_NEAR(m.steer_rate_rms, 0.1, 1e-9);
  EXPECT_NEAR(m.lat_jerk_rms, 2.0, 1e-9);
  EXPECT_NEAR(m.mean_speed_mps, 10.0, 1e-12);
}

// speed_ratio: the free-flow time for the distance driven over the time taken. 10 steps of 0.1 s at half
// the free-flow 10 m/s, then 10 standing: a quarter; a step backwards is no progress.
TEST(Metrics, SpeedRatioIsFreeFlowTimeOverTimeTaken) {
  MetricsAccumulator acc;
  for (int i = 0; i < 10; ++i) acc.AddProgress(0.5, 10.0, 0.1);
  Metrics m;
  acc.Finish(&m);
  EXPECT_EQ(m.speed_ratio, 0.0);  // no tracking samples: nothing filled
  acc.Add(0.0, 0.0, 0.0, 0.0, 5.0, 0.0, false, 0.1);
  acc.Finish(&m);
  EXPECT_NEAR(m.speed_ratio, 0.5, 1e-12);
  for (int i = 0; i < 10; ++i) acc.AddProgress(0.0, 10.0, 0.1);
  acc.Finish(&m);
  EXPECT_NEAR(m.speed_ratio, 0.25, 1e-12);
  acc.AddProgress(-3.0, 10.0, 0.0);
  acc.Finish(&m);
  EXPECT_NEAR(m.speed_ratio, 0.25, 1e-12);
  // Where the profile slows for a corner, keeping to it is full speed.
  MetricsAccumulator corner;
  corner.Add(0.0, 0.0, 0.0, 0.0, 4.0, 0.0, false, 0.1);
  for (int i = 0; i < 10; ++i) corner.AddProgress(0.4, 4.0, 0.1);
  corner.Finish(&m);
  EXPECT_NEAR(m.speed_ratio, 1.0, 1e-12);
}

// eval's confidence intervals, against values worked by hand: 10 samples 1..10 have mean 5.5, sample
// sd 3.0277, t(9) 2.262, so a half-width of 2.166.
TEST(Metrics, MeanWithCi95) {
  std::vector<double> x;
  for (int i = 1; i <= 10; ++i) x.push_back(i);
  const MeanCi a = MeanWithCi95(x);
  EXPECT_EQ(a.n, 10);
  EXPECT_DOUBLE_EQ(a.mean, 5.5);
  EXPECT_NEAR(a.ci95, 2.262 * 3.0276503540974917 / std::sqrt(10.0), 1e-12);
  const MeanCi two = MeanWithCi95({1.0, 3.0});  // sd sqrt(2), t(1) 12.706
  EXPECT_NEAR(two.ci95, 12.706 * std::sqrt(2.0) / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(MeanWithCi95(std::vector<double>(40, 2.0)).ci95, 0.0, 1e-15);
  const MeanCi one = MeanWithCi95({0.25});
  EXPECT_EQ(one.mean, 0.25);
  EXPECT_TRUE(std::isnan(one.ci95));
  EXPECT_TRUE(std::isnan(MeanWithCi95({}).mean));
}

// The reward's terms, against a value worked by hand, and each weight moving it the right way.
TEST(Reward, TermsAndWeights) {
  RewardWeights w;
  RewardInputs in;
  in.l = -0.4;
  in.l_dot = 0.5;
  in.l_ddot = -2.0;
  in.dtheta = 0.1;
  in.ds = 1.0;
  in.v_ref = 10.0;
  in.dt = 0.1;
  in.steer_rate = -0.2;
  in.lat_jerk = 4.0;
  // -1(0.4) - 0.2(0.5) - 0.05(2) - 0.5(0.1) + 0.5(1.0) - 0.1(0.2) - 0.005(4) = -0.19
  EXPECT_NEAR(Reward(w, in), -0.4 - 0.1 - 0.1 - 0.05 + 0.5 - 0.02 - 0.02, 1e-12);
  RewardInputs crash = in;
  crash.collision = true;
  EXPECT_NEAR(Reward(w, crash), Reward(w, in) - w.collision, 1e-12);
  crash.off_road = true;
  EXPECT_NEAR(Reward(w, crash), Reward(w, in) - w.collision - w.off_road, 1e-12);
  // Progress is capped at 1.5 steps' worth and may go negative (backwards), down to -1.
  RewardInputs fast = in, back = in;
  fast.ds = 10.0;
  back.ds = -10.0;
  EXPECT_NEAR(Reward(w, fast) - Reward(w, in), w.progress * 0.5, 1e-12);
  EXPECT_NEAR(Reward(w, back) - Reward(w, in), -w.progress * 2.0, 1e-12);
  // Each weight scales its own term only: zero weights, zero reward.
  RewardWeights none{0, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(Reward(none, crash), 0.0);
  RewardWeights lateral = none;
  lateral.l = 3.0;
  EXPECT_NEAR(Reward(lateral, in), -1.2, 1e-12);
}

TEST(SpeedProfile, RespectsLateralAccelerationAndBrakesAhead) {
  const ReferenceLine line = ReferenceLine::FromPolyline(Points(IntegrateProfile(BuiltinProfile("clothoid_road"), 1.0)));
  const SpeedProfile profile(line, 4.0, 2.0);
  for (double s = 0; s < line.length(); s += 0.5) {
    const double v = profile.At(s);
    ASSERT_LE(v * v * std::abs(line.At(s).kappa), 4.0 * 1.02) << s;
  }
  // Braking: the profile never demands more than 2 m/s^2 of deceleration.
  for (double s = 0; s + 1.0 < line.length(); s += 1.0) {
    const double a = profile.At(s), b = profile.At(s + 1.0);
    ASSERT_GE(b * b, a * a - 2.0 * 2.0 * 1.0 - 1e-3) << s;  // tolerance: linear interpolation between samples
  }
  // R = 25 m arcs: 10 m/s.
  double slowest = 1e9;
  for (double s = 0; s < line.length(); s += 0.5) slowest = std::min(slowest, profile.At(s));
  EXPECT_NEAR(slowest, 10.0, 0.3);
}

// The profile must not brake on a straight, nor on a straight digitised with the jitter of an import
// once its reference is rounded: above every desired speed the CLI takes (70 m/s), with the limits the
// episodes use (4 m/s^2, and the curvature rate the steering follows).
TEST(SpeedProfile, DoesNotBrakeOnAStraightOrAJitteredOne) {
  const double rate = 0.5 * 0.52 / 2.7;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  std::vector<Eigen::Vector2d> straight, jittered;
  for (int i = 0; i <= 60; ++i) {
    straight.emplace_back(10.0 * i, 0.0);
    jittered.emplace_back(10.0 * i, i == 0 || i == 60 ? 0.0 : jitter(rng));
  }
  ReferenceLine::Options o;
  o.fit_target = 0.002;
  o.corridor.assign(jittered.size(), 0.3 - o.fit_target);
  for (const ReferenceLine& line : {ReferenceLine::FromPolyline(straight), ReferenceLine::FromPolyline(jittered, o)}) {
    const SpeedProfile profile(line, 4.0, 2.0, 1.0, rate);
    double slowest = INFINITY;
    for (double s = 0; s <= line.length(); s += 0.5) slowest = std::min(slowest, profile.At(s));
    EXPECT_GT(slowest, 70.0);
  }
  // The jitter followed (as before the rounding) does brake: the test can tell.
  ReferenceLine::Options raw;
  raw.fit_target = 0.02;
  const SpeedProfile followed(ReferenceLine::FromPolyline(jittered, raw), 4.0, 2.0, 1.0, rate);
  double slowest = INFINITY;
  for (double s = 0; s <= 600.0; s += 0.5) slowest = std::min(slowest, followed.At(s));
  EXPECT_LT(slowest, 70.0);
}

}  // namespace
}  // namespace ft
