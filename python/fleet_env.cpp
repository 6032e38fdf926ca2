// CoreFleetEnv: several egos in one SUMO, stepped together from Python (frenettrack.FleetEnv wraps it).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "common/errors.h"
#include "common/format.h"
#include "plugin/scenario/bundled.h"
#include "plugin/scenario/episode.h"
#include "plugin/scenario/metrics_json.h"
#include "plugin/scenario/scenario.h"
#include "plugin/scenario/sumo_env.h"
#include "plugin/sumo/session.h"
#include "policy/learned/learned_controller.h"
#include "policy/learned/observation.h"
#include "python/bindings.h"
#include "python/env_util.h"

namespace py = pybind11;

namespace ft::py_bind {
namespace {

// Several egos in one SUMO (libsumo, or SUMO over TraCI), stepped together from Python: the SumoFleetEnvironment that `train`
// explores with. Rows of the arrays are egos; masks say which ego acts on its row next and which row's
// reward and flags are real (the ego acted in that step). An ego whose episode ended waits to be
// re-inserted on a new route while the others drive on.
class CoreFleetEnv {
 public:
  CoreFleetEnv(const std::string& scenario, int egos, std::optional<long long> seed, const std::string& observation,
               const std::optional<std::string>& plant, std::optional<double> speed, std::optional<double> lag,
               std::optional<double> delay, const std::string& backend) {
    kind_ = ParseObservation(observation);
    const Backend b = ParseBackend(backend);
    if (egos < 1 || egos > 256) throw InputError("num_egos: expected 1 to 256, got " + std::to_string(egos));
    const std::optional<VehicleModel::Kind> kind = PlantArg(plant);
    const EgoConditions given{speed, lag, delay, std::nullopt};
    given.Check();
    const EgoConditionRanges fixed = EgoConditionRanges::Fixed(given);  // the scenario's own unless given
    if (seed) next_seed_ = Seed(*seed);
    scenario_ = Scenario::Load(scenario);
    if (!seed) next_seed_ = scenario_.seed;
    if (b == Backend::kLibsumo && g_libsumo_envs > 0) {
      throw RuntimeFailure("libsumo runs one simulation per process and another Env holds it; close() that one, "
                           "or use backend='traci'");
    }
    backend_ = b;
    fixed_ = fixed;
    plant_ = kind;
    egos_ = egos;
    Start();
    if (b == Backend::kLibsumo) libsumo_.Take();
    ObservationBounds(kind_, &low_, &high_);
  }
  ~CoreFleetEnv() {
    try {
      Close();
    } catch (...) {  // a destructor must not throw; close() reports failures when called directly
    }
  }
  void Close() {
    if (closed_) return;
    closed_ = true;
    libsumo_.Release();
    env_.reset();
    EndSession(&session_, failed_);
  }

  py::tuple Reset(std::optional<long long> seed) {
    Open();
    if (seed) next_seed_ = Seed(*seed);
    const std::uint64_t s = next_seed_++;
    if (failed_) {
      env_.reset();
      DropFailedSession(&session_);
      Start();
      failed_ = false;
    }
    {
      py::gil_scoped_release release;
      Guarded([&] { env_->Reset(s); });
    }
    (void)env_->current().TakeFinished();
    py::dict info;
    info["acting"] = Mask(false);
    return py::make_tuple(Observations(), info);
  }

  py::tuple Step(const py::array_t<double, py::array::forcecast>& actions) {
    Open();
    // Before env_ is read: a restart that failed leaves none.
    if (failed_) throw RuntimeFailure("step(): SUMO failed in an earlier step: call reset()");
    const auto n = static_cast<size_t>(env_->size());
    if (actions.size() != static_cast<py::ssize_t>(n)) {
      throw InputError("actions: expected " + std::to_string(n) + " values (one per ego, shape (n,) or (n, 1)), got " +
                       std::to_string(actions.size()));
    }
    if (env_->expired()) throw RuntimeFailure("step(): the simulation has run its scenario's duration: call reset()");
    actions_.resize(n);
    for (size_t i = 0; i < n; ++i) {
      const double a = actions.data()[i];
      if (!std::isfinite(a)) throw InputError("actions: expected finite values in [-1, 1], got " + Num(a) + " for ego " + std::to_string(i));
      actions_[i] = Eigen::VectorXf::Constant(1, static_cast<float>(a));
    }
    {
      py::gil_scoped_release release;
      Guarded([&] { env_->Step(actions_); });
    }
    const std::vector<VecSlot>& slots = env_->slots();
    py::array_t<float> rewards(static_cast<py::ssize_t>(n));
    py::array_t<bool> terminated(static_cast<py::ssize_t>(n)), truncated(static_cast<py::ssize_t>(n));
    for (size_t i = 0; i < n; ++i) {
      const bool real = slots[i].stepped;
      rewards.mutable_data()[i] = real ? static_cast<float>(slots[i].step.reward) : 0.0f;
      terminated.mutable_data()[i] = real && slots[i].step.terminated;
      truncated.mutable_data()[i] = real && slots[i].step.truncated;
    }
    py::dict info;
    info["acting"] = Mask(false);
    info["stepped"] = Mask(true);
    py::list episodes;
    for (const Metrics& m : env_->current().TakeFinished()) episodes.append(MetricsDict(m));
    info["episodes"] = episodes;
    // The rows of egos whose episode ended this step hold their last observation (as Env's final one).
    return py::make_tuple(Observations(true), rewards, terminated, truncated, info);
  }

  int size() const { return env_ ? env_->size() : 0; }
  bool expired() const {
    Open();
    if (!env_) throw RuntimeFailure("expired: SUMO failed and did not start again: call reset()");
    return env_->expired();
  }
  py::array_t<float> Bound(bool high) const { return Float32(high ? high_ : low_); }

 private:
  void Open() const {
    if (closed_) throw RuntimeFailure("the FleetEnv is closed");
  }
  void Start() {
    session_ = CreateSession(backend_);
    env_ = std::make_unique<SumoFleetEnvironment>(*session_, std::vector<Scenario>{scenario_}, kind_, fixed_,
                                                  RewardWeights{}, plant_, egos_);
  }
  template <typename F>
  void Guarded(F&& work) {
    GuardSumo(work, &failed_, "the episodes are lost");
  }
  py::array_t<bool> Mask(bool stepped) const {
    const std::vector<VecSlot>& slots = env_->slots();
    py::array_t<bool> m(static_cast<py::ssize_t>(slots.size()));
    for (size_t i = 0; i < slots.size(); ++i) m.mutable_data()[i] = stepped ? slots[i].stepped : slots[i].acts;
    return m;
  }
  // One row per ego: what it acts on next, or (`last`) its final observation when this step ended it;
  // zeros for an ego that is waiting to enter.
  py::array_t<float> Observations(bool last = false) const {
    const std::vector<VecSlot>& slots = env_->slots();
    const auto k = static_cast<py::ssize_t>(low_.size());
    py::array_t<float> a({static_cast<py::ssize_t>(slots.size()), k});
    float* p = a.mutable_data();
    for (size_t i = 0; i < slots.size(); ++i) {
      const Eigen::VectorXd* o = slots[i].acts ? &slots[i].obs : (last && slots[i].stepped) ? &slots[i].step.obs : nullptr;
      for (py::ssize_t j = 0; j < k; ++j) {
        p[static_cast<py::ssize_t>(i) * k + j] = o ? static_cast<float>(std::clamp((*o)(j), low_(j), high_(j))) : 0.0f;
      }
    }
    return a;
  }

  Scenario scenario_;
  ObservationKind kind_ = ObservationKind::kFrenet;
  Backend backend_ = Backend::kLibsumo;
  EgoConditionRanges fixed_;
  std::optional<VehicleModel::Kind> plant_;
  int egos_ = 1;
  LibsumoHold libsumo_;
  bool failed_ = false, closed_ = false;
  std::unique_ptr<Session> session_;
  std::unique_ptr<SumoFleetEnvironment> env_;
  std::uint64_t next_seed_ = 1;
  std::vector<Eigen::VectorXf> actions_;
  Eigen::VectorXd low_, high_;
};

}  // namespace

void BindFleetEnv(py::module_& m) {
  py::class_<CoreFleetEnv>(m, "CoreFleetEnv", "Several egos in one SUMO (wrapped by frenettrack.FleetEnv)")
      .def(py::init<const std::string&, int, std::optional<long long>, const std::string&,
                    const std::optional<std::string>&, std::optional<double>, std::optional<double>,
                    std::optional<double>, const std::string&>(),
           py::arg("scenario"), py::arg("num_egos"), py::arg("seed") = py::none(), py::arg("observation") = "frenet",
           py::arg("plant") = py::none(), py::arg("speed") = py::none(), py::arg("lag") = py::none(),
           py::arg("delay") = py::none(), py::arg("backend") = "libsumo")
      .def("reset", &CoreFleetEnv::Reset, py::arg("seed") = py::none())
      .def("step", &CoreFleetEnv::Step, py::arg("actions"))
      .def("close", &CoreFleetEnv::Close)
      .def("low", [](const CoreFleetEnv& e) { return e.Bound(false); })
      .def("high", [](const CoreFleetEnv& e) { return e.Bound(true); })
      .def_property_readonly("num_egos", &CoreFleetEnv::size)
      .def_property_readonly("expired", &CoreFleetEnv::expired);
}

}  // namespace ft::py_bind
