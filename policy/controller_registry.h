#pragma once
// Every controller by name: the built-in classic and learned ones and any a program adds. `run`, `eval`,
// `test`, `train` and the Python module find controllers here, so a controller registered by a program
// that links FrenetTrack (then calls ft::RunCli) is usable by name in all of them.
//
//   ft::ControllerRegistry::Global().Add({"my_pid", "a PID on the lateral error",
//       ft::ControllerInfo::Kind::kClassic, [](const ft::ControllerContext& c) {
//         return std::make_unique<MyPid>(c.vehicle);
//       }});
//
// A controller implements ft::Controller (policy/control/tracking_state.h): Reset() before each episode, then
// Act(state) once per step, returning the steering angle and acceleration commands.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "policy/classic/classic_controller.h"
#include "policy/control/tracking_state.h"
#include "policy/learned/action_map.h"
#include "policy/learned/observation.h"

namespace ft {

/// What a controller is built with.
struct ControllerContext {
  // Not an aggregate: the car defaults to the plant's.
  ControllerContext(const VehicleParams& v = {}, const ActuatorParams& a = {}, std::string p = "", const TyreParams& c = {})
      : vehicle(v), actuator(a), policy(std::move(p)), car(c) {}
  VehicleParams vehicle;
  ActuatorParams actuator;  ///< the actuator the controller may assume (its model of the plant)
  std::string policy;       ///< a policy file, for learned controllers (empty for classic ones)
  TyreParams car;           ///< the car the dynamic-model controllers assume (default: the dynamic plant's)
};

struct ControllerInfo {
  enum class Kind { kClassic, kLearned };
  std::string name;
  std::string description;
  Kind kind = Kind::kClassic;
  std::function<std::unique_ptr<Controller>(const ControllerContext&)> make;
  /// The built-in classic controllers also come as a ClassicController, whose gains can be set (`bench track`).
  std::function<std::unique_ptr<ClassicController>(const ControllerContext&)> make_tunable;
  // Learned controllers: how `train` makes their policy and where the bundled one is.
  std::string algorithm;  ///< "ddpg", "td3" or "ppo"
  ObservationKind observation = ObservationKind::kFrenet;
  std::string bundled_policy;  ///< relative to the data folder ("policy/models/ddpg_frenet.policy"), or ""
  ResidualBase residual_base = ResidualBase::kFeedForward;  ///< what the action is a residual on

  bool learned() const { return kind == Kind::kLearned; }
};

class ControllerRegistry {
 public:
  /// The process's registry, with the built-in controllers in it.
  static ControllerRegistry& Global();

  /// @throws InputError for an empty or taken name, or no factory.
  void Add(ControllerInfo info);
  /// nullptr when no controller has that name.
  const ControllerInfo* Find(const std::string& name) const;
  /// @throws InputError "unknown controller 'x' (known: a, b, ...)".
  const ControllerInfo& Get(const std::string& name) const;
  /// In registration order (the built-ins first).
  std::vector<std::string> Names() const;
  /// Builds `name` with `context`. @throws InputError for an unknown name or a learned one without a policy.
  std::unique_ptr<Controller> Make(const std::string& name, const ControllerContext& context) const;

 private:
  ControllerRegistry() = default;
  std::vector<ControllerInfo> entries_;
};

}  // namespace ft
