#pragma once
// What the classic controllers share: the vehicle and actuator they assume, a copy of the steering actuator
// fed with their own commands (so they can predict the pose at which a new command takes effect), and the
// shared longitudinal law (policy/control/longitudinal.h).

#include <string>
#include <vector>

#include "policy/classic/local_reference.h"
#include "policy/control/longitudinal.h"
#include "policy/control/steering_actuator.h"
#include "policy/control/tracking_state.h"

namespace ft {

struct ControllerConfig {
  // Not an aggregate: most callers name the vehicle and actuator only, and the car defaults to the plant's.
  ControllerConfig(const VehicleParams& v = {}, const ActuatorParams& a = {}, const TyreParams& c = {})
      : vehicle(v), actuator(a), car(c) {}
  VehicleParams vehicle;
  ActuatorParams actuator;  ///< the actuator the controller assumes (its model), not necessarily the plant's
  TyreParams car;           ///< the tyres, mass and inertia the dynamic-model controllers assume
};

/// The lateral error model a model-based controller plans with.
enum class ErrorModel { kKinematic, kDynamic };
/// Whether a law on `model` plans on the dynamic one for `car`: not where its tyres do not slip (the
/// kinematic model is the dynamic one's limit there, with the exact steering geometry).
inline bool PlansDynamic(ErrorModel model, const TyreParams& car) { return model == ErrorModel::kDynamic && car.slips; }

/// A tunable gain: its name and where it lives.
struct GainRef {
  const char* name;
  double* value;
};

class ClassicController : public Controller {
 public:
  explicit ClassicController(const ControllerConfig& config);
  void Reset() override;
  ControlAction Act(const TrackingState& state) final;
  /// True when the law regulates the front axle (Stanley); its errors are judged there when tuning.
  virtual bool front_axle_law() const { return false; }
  /// The controller's tunable gains (all positive), by name.
  virtual std::vector<GainRef> Gains() = 0;
  /// Sets gain `name`. @throws InputError for an unknown name or a value that is not positive and finite.
  void SetGain(const std::string& name, double value);
  /// The command really sent after this step's Act, when something changed it (a learned residual on
  /// top): the actuator model then predicts with what is in flight.
  void Sent(double t, double steer) { model_.Command(t, steer); }

 protected:
  /// Steering command for this state; `model()` already holds the commands sent so far.
  virtual double Steer(const TrackingState& state) = 0;
  /// The pose `horizon` s ahead with the commands already sent.
  PredictedPose Predict(const TrackingState& state, double horizon) const;
  /// The same on the linear-tyre dynamic bicycle of `config().car` (dynamic_model.h).
  PredictedPose PredictDynamic(const TrackingState& state, double horizon) const;
  const ControllerConfig& config() const { return config_; }

 private:
  ControllerConfig config_;
  SteeringActuator model_;
  LongitudinalGains longitudinal_;
  bool started_ = false;
};

}  // namespace ft
