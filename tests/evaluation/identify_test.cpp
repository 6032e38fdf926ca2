// identify: the car fitted to drives of the dynamic plant, and the car file that --car reads.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/errors.h"
#include "plugin/evaluation/identify.h"
#include "plugin/vehicle/vehicle_model.h"
#include "tests/common/test_util.h"

namespace ft {
namespace {

// The plant weaving at `speed` (steering commands a sum of sines), each 0.1 s step kept as a recording
// keeps it: the state at its end and the command sent at its start.
Drive Weave(VehicleModel::Kind kind, double speed, const TyreParams& car, const std::string& name) {
  Drive d;
  d.name = name;
  d.actuator = ActuatorParams{0.2, 0.1};
  VehicleModel plant(kind, VehicleParams(), d.actuator, car);
  VehicleState s0;
  s0.v = speed;
  plant.Reset(s0);
  for (int k = 0; k < 600; ++k) {
    const double t = 0.1 * k;
    const double u = 0.02 * std::sin(0.9 * t) + 0.01 * std::sin(2.3 * t + 1.0) + 0.005 * std::sin(5.1 * t);
    plant.Step(ControlAction{u, 0.0}, 0.1);
    d.states.push_back(plant.state());
    d.commands.push_back(u);
  }
  return d;
}

TEST(Identify, RecoversTheDynamicPlantsCarFromItsMotion) {
  TyreParams truth;
  truth.cornering_front = 7.0e4;  // not the defaults, so that a fit returning them would fail
  truth.cornering_rear = 1.2e5;
  truth.yaw_inertia = 2900.0;
  truth.cg_to_front = 1.35;
  const CarFit fit = FitCar({Weave(VehicleModel::Kind::kDynamic, 12.0, truth, "a"),
                             Weave(VehicleModel::Kind::kDynamic, 20.0, truth, "b")},
                            VehicleParams(), truth.mass);
  EXPECT_GT(fit.samples, 1000);
  EXPECT_NEAR(fit.car.cornering_front, truth.cornering_front, 0.01 * truth.cornering_front);
  EXPECT_NEAR(fit.car.cornering_rear, truth.cornering_rear, 0.01 * truth.cornering_rear);
  EXPECT_NEAR(fit.car.cg_to_front, truth.cg_to_front, 0.01);
  EXPECT_NEAR(fit.car.yaw_inertia, truth.yaw_inertia, 0.01 * truth.yaw_inertia);
  EXPECT_GT(fit.side_r2, 0.99);
  EXPECT_GT(fit.turn_r2, 0.99);
}

TEST(Identify, AKinematicDriveIsRefusedNamingIt) {
  try {
    FitCar({Weave(VehicleModel::Kind::kKinematic, 15.0, TyreParams(), "runs/kinematic")}, VehicleParams(), 1500.0);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("runs/kinematic: no tyre slip"), std::string::npos) << e.what();
  }
}

TEST(Identify, ACarFileIsReadAndABadOneIsOneErrorNamingFileAndKey) {
  test::TempDir dir;
  const auto good = dir.Write("car.json", R"({"car": {"mass": 1400, "yaw_inertia": 2500, "cg_to_front": 1.3,
      "cornering_front": 80000, "cornering_rear": 95000}, "fit": {"samples": 10}})");
  const TyreParams t = LoadCarFile(good.string());
  EXPECT_EQ(t.mass, 1400.0);
  EXPECT_EQ(t.cornering_rear, 95000.0);
  for (const auto& [text, needle] : std::vector<std::pair<std::string, std::string>>{
           {"{}", "car: expected an object"},
           {R"({"car": {"mass": 1400}})", "car.yaw_inertia: missing"},
           {R"({"car": {"mass": -1, "yaw_inertia": 1, "cg_to_front": 1, "cornering_front": 1, "cornering_rear": 1}})",
            "car.mass: expected a positive number"},
           {R"({"car": {"mas": 1}})", "car.mas: unknown key"}}) {
    const auto bad = dir.Write("bad.json", text);
    try {
      LoadCarFile(bad.string());
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad.string() + ": " + needle), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace ft
