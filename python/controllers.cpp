// Controllers from Python: the same controllers `run` builds by name (MakeNamedController), acting on a
// TrackingState (a full Command) or, for learned ones, on an observation vector (the raw action).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>

#include "common/errors.h"
#include "plugin/scenario/car_file.h"
#include "plugin/scenario/controller_choice.h"
#include "plugin/scenario/scenario.h"
#include "policy/controller_factory.h"
#include "policy/learned/learned_controller.h"
#include "python/bindings.h"

namespace py = pybind11;

namespace ft::py_bind {
namespace {

class PyController {
 public:
  PyController(const std::string& name, const std::optional<std::string>& policy,
               const std::optional<std::string>& scenario, const std::optional<std::string>& car) {
    EgoSpec ego;  // the default car and actuator unless a scenario says otherwise
    std::string fallback;
    if (scenario) {
      const Scenario s = Scenario::Load(*scenario);
      ego = s.ego;
      fallback = s.policy.string();
    }
    controller_ = MakeNamedController(name, policy.value_or(""), fallback, ego.vehicle, ego.actuator,
                                      ControllerKeys{"name", "policy"}, car ? LoadCarFile(*car) : PlantCar(ego.plant));
    learned_ = dynamic_cast<LearnedController*>(controller_.get());
  }

  py::object Act(const py::handle& x) {
    if (py::isinstance<TrackingState>(x)) {
      const TrackingState& state = x.cast<const TrackingState&>();
      ControlAction c;
      {
        const WorkTimer timer;
        c = controller_->Act(state);
      }
      return py::cast(c);
    }
    if (!learned_) {
      throw InputError(controller_->name() +
                       ": act() takes the tracking state (env.state), not an observation vector: a classic "
                       "controller steers from the reference geometry");
    }
    if (learned_->base() != ResidualBase::kFeedForward) {
      throw InputError(controller_->name() + ": its action is a residual on " + ResidualBaseName(learned_->base()) +
                       ", which env.step(action) does not apply: pass env.state to act() for its Command");
    }
    const auto obs = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(x);
    if (!obs || obs.ndim() != 1) {
      throw InputError(controller_->name() + ": act() expected a TrackingState or a 1-D observation array");
    }
    const Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(obs.data(), obs.shape(0));
    py::array_t<float> a(1);
    const WorkTimer timer;
    a.mutable_data()[0] = learned_->ActOnObservation(v);
    return std::move(a);
  }

  void Reset() { controller_->Reset(); }
  std::string name() const { return controller_->name(); }
  bool learned() const { return learned_ != nullptr; }
  py::object observation() const {
    if (!learned_) return py::none();
    return py::str(learned_->observation() == ObservationKind::kFrenet ? "frenet" : "cartesian");
  }
  Controller& controller() { return *controller_; }

 private:
  std::unique_ptr<Controller> controller_;
  LearnedController* learned_ = nullptr;
};

}  // namespace

Controller& ControllerOf(py::handle h) { return h.cast<PyController&>().controller(); }

void BindControllers(py::module_& m) {
  py::class_<PyController>(m, "Controller", "A FrenetTrack controller (classic or learned)")
      .def(py::init<const std::string&, const std::optional<std::string>&, const std::optional<std::string>&,
                    const std::optional<std::string>&>(),
           py::arg("name"), py::arg("policy") = py::none(), py::arg("scenario") = py::none(), py::arg("car") = py::none())
      .def("act", &PyController::Act, py::arg("obs_or_state"),
           "TrackingState -> Command; for a learned controller also an observation -> its action in [-1, 1]")
      .def("reset", &PyController::Reset, "Forget the previous episode (call before each)")
      .def_property_readonly("name", &PyController::name)
      .def_property_readonly("learned", &PyController::learned)
      .def_property_readonly("observation", &PyController::observation,
                             "'frenet' or 'cartesian' for a learned controller, None for a classic one");
  m.def("controller_names", [] { return ControllerNames(); }, "The names make() knows");
}

}  // namespace ft::py_bind
