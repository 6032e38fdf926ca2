// CoreEnv: one Episode over one SUMO session, stepped from Python. The Python Env (frenettrack/env.py)
// wraps it in Gymnasium's API; this side does the work with the GIL released while SUMO steps.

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

class CoreEnv {
 public:
  CoreEnv(const std::string& scenario, const std::string& backend, std::optional<long long> seed,
          const std::string& observation, const std::optional<std::string>& plant, std::optional<double> speed,
          std::optional<double> lag, std::optional<double> delay, bool gui, bool shield) {
    kind_ = ParseObservation(observation);
    EpisodeOptions eo;
    eo.shield = shield;
    eo.conditions = EgoConditions{speed, lag, delay, PlantArg(plant)};
    eo.conditions.Check();
    if (seed) next_seed_ = Seed(*seed);  // checked before the scenario is loaded, as the other arguments
    eo.gui = gui;
    SessionOptions so;
    so.backend = ParseBackend(backend);
    so.gui = gui;
    if (gui && so.backend != Backend::kTraci) throw InputError("backend: sumo-gui runs over TraCI: use backend='traci'");
    scenario_ = Scenario::Load(scenario);
    if (scenario_.egos.size() > 1) {
      throw InputError(scenario_.file.string() + ": egos: an Env drives one ego; this scenario has " +
                       std::to_string(scenario_.egos.size()));
    }
    if (so.backend == Backend::kLibsumo && g_libsumo_envs > 0) {
      throw RuntimeFailure("backend 'libsumo': libsumo runs one simulation per process and another Env holds it; "
                           "close() that one, or use backend='traci' or VectorEnv");
    }
    so_ = so;
    eo_ = eo;
    session_ = CreateSession(so);
    episode_ = std::make_unique<Episode>(*session_, scenario_, eo);
    if (so.backend == Backend::kLibsumo) libsumo_.Take();
    if (!seed) next_seed_ = scenario_.seed;  // else the constructor's, set above
    ObservationBounds(kind_, &low_, &high_);
  }

  ~CoreEnv() {
    try {
      Close();
    } catch (...) {  // a destructor must not throw; close() reports failures when called directly
    }
  }

  void Close() {
    if (closed_) return;
    closed_ = true;
    libsumo_.Release();
    episode_.reset();
    EndSession(&session_, failed_);
  }

  py::tuple Reset(std::optional<long long> seed) {
    Open();
    if (seed) next_seed_ = Seed(*seed);
    seed_ = next_seed_++;
    if (failed_) Restart();
    EpisodeStep st;
    {
      py::gil_scoped_release release;
      const WorkTimer timer;
      Guarded([&] { st = episode_->Reset(seed_); });
    }
    return Took(st, true);
  }

  py::tuple Step(const py::handle& action) {
    Open();
    if (!running_) throw RuntimeFailure("step(): the episode has ended (or never began): call reset() first");
    ControlAction command;
    if (py::isinstance<ControlAction>(action)) {
      command = action.cast<ControlAction>();
      if (!std::isfinite(command.steer) || !std::isfinite(command.accel)) {
        throw InputError("action: expected a Command with finite steer and accel");
      }
    } else {
      const float a = ActionValue(action);
      const WorkTimer timer;
      command = MapLearnedAction(a, state_, scenario_.ego.vehicle);
    }
    EpisodeStep st;
    {
      py::gil_scoped_release release;
      const WorkTimer timer;
      Guarded([&] { st = episode_->Step(command); });
    }
    return Took(st, false);
  }

  /// The whole episode in C++ with `controller` (as `frenettrack run`), for comparing per-step costs: its
  /// metrics, plus loop_step_us, the mean wall time of a step after the first (loading excluded).
  py::dict RunEpisodeInCpp(const py::handle& controller, long long seed) {
    Open();
    const std::uint64_t s = Seed(seed);
    Controller& c = ControllerOf(controller);
    if (failed_) Restart();
    RunOutcome r;
    std::chrono::steady_clock::time_point first, last;
    long n = 0;
    {
      py::gil_scoped_release release;
      Guarded([&] {
        r = RunEpisode(*episode_, c, s, [&](const EpisodeStep&, const ControlAction&) {
          last = std::chrono::steady_clock::now();
          if (n++ == 0) first = last;
        });
      });
    }
    running_ = false;
    py::dict d = MetricsDict(r.metrics);
    d["background_vehicles"] = episode_->generated_vehicles();
    d["reason"] = r.reason;
    d["loop_step_us"] = n > 1 ? std::chrono::duration<double, std::micro>(last - first).count() / static_cast<double>(n - 1) : 0.0;
    return d;
  }

  py::array_t<float> Observation() const { return Float32(obs_.cwiseMax(low_).cwiseMin(high_)); }

  const TrackingState& state() const { return state_; }
  py::dict EpisodeMetrics() const {
    Metrics m = Current().CurrentMetrics();
    m.controller = "python";
    py::dict d = MetricsDict(m);
    d["background_vehicles"] = Current().generated_vehicles();
    return d;
  }
  py::array_t<float> Bound(bool high) const { return Float32(high ? high_ : low_); }
  std::uint64_t seed() const { return seed_; }
  int restarts() const { return restarts_; }
  double target_speed() const { return Current().target_speed(); }
  std::vector<std::pair<double, double>> ReferencePolyline() const {
    std::vector<std::pair<double, double>> out;
    for (const auto& p : Current().reference().line.sample_points()) out.emplace_back(p.x(), p.y());
    return out;
  }

 private:
  void Open() const {
    if (closed_) throw RuntimeFailure("the Env is closed");
  }
  // The episode, which a restart of SUMO that failed leaves unset until a reset() succeeds.
  const Episode& Current() const {
    Open();
    if (!episode_) throw RuntimeFailure("SUMO failed and did not start again: call reset()");
    return *episode_;
  }

  template <typename F>
  void Guarded(F&& work) {
    running_ = false;  // until the work is done: a failure ends the episode
    GuardSumo(work, &failed_, "the episode is lost");
  }

  void Restart() {
    episode_.reset();
    DropFailedSession(&session_);
    session_ = CreateSession(so_);
    episode_ = std::make_unique<Episode>(*session_, scenario_, eo_);
    failed_ = false;
    ++restarts_;
  }

  static float ActionValue(const py::handle& action) {
    double a = NAN;
    if (py::isinstance<py::float_>(action) || py::isinstance<py::int_>(action)) {
      a = action.cast<double>();
    } else {
      const auto arr = py::array_t<double, py::array::forcecast>::ensure(action);
      if (!arr || arr.size() != 1) throw InputError("action: expected an array of shape (1,) in [-1, 1] or a Command");
      a = *arr.data();
    }
    if (!std::isfinite(a)) throw InputError("action: expected a finite value in [-1, 1], got " + Num(a));
    return static_cast<float>(a);  // outside [-1, 1] is clipped, as the action space's bounds say
  }

  py::tuple Took(const EpisodeStep& st, bool first) {
    state_ = st.state;
    BuildObservation(kind_, state_, &obs_);
    const bool end = st.terminated || st.truncated;
    running_ = !end;
    // The keys are made once (and never freed: no Python objects may be destroyed after the interpreter).
    struct Keys {
      py::str t{"t"}, s{"s"}, l{"l"}, heading_error{"heading_error"}, v{"v"}, collisions{"collisions"},
          leader_gap{"leader_gap"}, off_lane{"off_lane"};
    };
    static const Keys* const k = new Keys();
    py::dict info;
    info[k->t] = st.state.t;
    info[k->s] = st.state.s;
    info[k->l] = st.state.l;
    info[k->heading_error] = st.state.dtheta;
    info[k->v] = st.state.v;
    info[k->collisions] = episode_->collisions();
    info[k->leader_gap] = st.state.leader_gap;
    info[k->off_lane] = st.off_lane;
    if (end) {
      info["reason"] = st.reason;
      info["episode"] = EpisodeMetrics();
    }
    if (first) return py::make_tuple(Observation(), info);
    return py::make_tuple(Observation(), st.reward, st.terminated, st.truncated, info);
  }

  Scenario scenario_;
  ObservationKind kind_ = ObservationKind::kFrenet;
  std::unique_ptr<Session> session_;
  std::unique_ptr<Episode> episode_;
  SessionOptions so_;
  EpisodeOptions eo_;
  LibsumoHold libsumo_;
  bool closed_ = false, running_ = false, failed_ = false;
  int restarts_ = 0;  ///< SUMO starts after failures
  std::uint64_t next_seed_ = 1, seed_ = 0;
  TrackingState state_;
  Eigen::VectorXd obs_, low_, high_;
};

}  // namespace

void BindEnv(py::module_& m) {
  m.def("libsumo_in_use", [] { return g_libsumo_envs > 0; }, "Whether an Env of this process holds libsumo");
  m.def("set_data_dir", [](const std::string& dir) { SetBundledRoot(dir); }, py::arg("dir"),
        "Where the bundled policies and scenarios are looked for first (an installed package's share/frenettrack)");
  py::class_<CoreEnv>(m, "CoreEnv", "One ego's episode over SUMO (wrapped by frenettrack.Env)")
      .def(py::init<const std::string&, const std::string&, std::optional<long long>, const std::string&,
                    const std::optional<std::string>&, std::optional<double>, std::optional<double>,
                    std::optional<double>, bool, bool>(),
           py::arg("scenario"), py::arg("backend") = "libsumo", py::arg("seed") = py::none(),
           py::arg("observation") = "frenet", py::arg("plant") = py::none(), py::arg("speed") = py::none(),
           py::arg("lag") = py::none(), py::arg("delay") = py::none(), py::arg("gui") = false,
           py::arg("shield") = false)
      .def("reset", &CoreEnv::Reset, py::arg("seed") = py::none())
      .def("step", &CoreEnv::Step, py::arg("action"))
      .def("run_episode", &CoreEnv::RunEpisodeInCpp, py::arg("controller"), py::arg("seed"))
      .def("close", &CoreEnv::Close)
      .def("metrics", &CoreEnv::EpisodeMetrics)
      .def("low", [](const CoreEnv& e) { return e.Bound(false); })
      .def("high", [](const CoreEnv& e) { return e.Bound(true); })
      .def("reference_polyline", &CoreEnv::ReferencePolyline)
      .def_property_readonly("state", [](const CoreEnv& e) { return e.state(); })  // a copy
      .def_property_readonly("seed", &CoreEnv::seed)
      .def_property_readonly("target_speed", &CoreEnv::target_speed)
      .def_property_readonly("sumo_restarts", &CoreEnv::restarts);
}

}  // namespace ft::py_bind
