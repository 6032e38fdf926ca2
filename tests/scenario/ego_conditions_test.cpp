// The ego's conditions in both forms: overrides over a scenario's own, and the ranges training draws from.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/errors.h"
#include "plugin/scenario/ego_conditions.h"
#include "policy/learning/components.h"

namespace ft {
namespace {

TEST(EgoConditions, UnsetMeansTheScenariosOwn) {
  const EgoConditions none;
  EXPECT_EQ(none.SpeedOr(10.0), 10.0);
  EXPECT_EQ(none.ActuatorOr({0.2, 0.1}).lag, 0.2);
  EXPECT_EQ(none.PlantOr(VehicleModel::Kind::kDynamic), VehicleModel::Kind::kDynamic);
  const EgoConditions some{12.0, std::nullopt, 0.3, VehicleModel::Kind::kKinematic};
  EXPECT_EQ(some.SpeedOr(10.0), 12.0);
  const ActuatorParams a = some.ActuatorOr({0.2, 0.1});
  EXPECT_EQ(a.lag, 0.2);  // only what is set changes
  EXPECT_EQ(a.delay, 0.3);
  EXPECT_EQ(some.PlantOr(VehicleModel::Kind::kDynamic), VehicleModel::Kind::kKinematic);
}

TEST(EgoConditions, ABadValueIsOneErrorNamingTheKey) {
  const auto message = [](const EgoConditions& c, const std::string& prefix) {
    try {
      c.Check(prefix);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(EgoConditions{-1.0, {}, {}, {}}, "--"), "--speed: expected a positive number of m/s, got -1");
  EXPECT_EQ(message(EgoConditions{{}, NAN, {}, {}}, ""), "lag: expected s >= 0, got nan");
  EXPECT_EQ(message(EgoConditions{{}, {}, -0.5, {}}, ""), "delay: expected s >= 0, got -0.5");
  EXPECT_EQ(message(EgoConditions{15.0, 0.0, 0.0, {}}, ""), "accepted");
}

TEST(EgoConditionRanges, DrawsTheActuatorThenTheSpeedAndNothingForWhatIsUnset) {
  EgoConditionRanges r;
  Rng rng(7), copy(7);
  auto [speed, actuator] = r.Draw(rng, 10.0, {0.2, 0.1});
  EXPECT_EQ(speed, 10.0);
  EXPECT_EQ(actuator.lag, 0.2);
  EXPECT_EQ(rng.State(), copy.State()) << "an unset range drew";
  r.speed = EgoConditionRanges::Range{2.0, 20.0};
  r.lag = EgoConditionRanges::Range{0.1, 0.3};
  r.delay = EgoConditionRanges::Range{0.05, 0.2};
  std::tie(speed, actuator) = r.Draw(rng, 10.0, {0.2, 0.1});
  const double u_lag = copy.Uniform(), u_delay = copy.Uniform(), u_speed = copy.Uniform();
  EXPECT_EQ(actuator.lag, 0.1 + 0.2 * u_lag);
  EXPECT_EQ(actuator.delay, 0.05 + 0.15 * u_delay);
  EXPECT_EQ(speed, 2.0 + 18.0 * u_speed);
}

TEST(EgoConditionRanges, TheSlowShareTakesBothMaximaAndFixedValuesStillDraw) {
  EgoConditionRanges r;
  r.lag = EgoConditionRanges::Range{0.1, 0.3};
  r.delay = EgoConditionRanges::Range{0.05, 0.2};
  r.slow_share = 1.0;
  Rng rng(3);
  const auto [speed, actuator] = r.Draw(rng, 10.0, {0.2, 0.1});
  EXPECT_EQ(actuator.lag, 0.3);
  EXPECT_EQ(actuator.delay, 0.2);
  EXPECT_EQ(speed, 10.0);
  // A fixed value is a range of one value: drawn (as a range is), so a fixed run's draws match a ranged one's.
  const EgoConditionRanges fixed = EgoConditionRanges::Fixed(EgoConditions{12.0, std::nullopt, std::nullopt, std::nullopt});
  Rng a(5), b(5);
  EXPECT_EQ(fixed.Draw(a, 10.0, {0.2, 0.1}).first, 12.0);
  b.Uniform();
  EXPECT_EQ(a.State(), b.State());
}

}  // namespace
}  // namespace ft
