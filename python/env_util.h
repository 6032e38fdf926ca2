#pragma once
// What the Python environments (env.cpp: CoreEnv, fleet_env.cpp: CoreFleetEnv) share: argument checks,
// numpy conversion and surviving a SUMO that failed.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "common/errors.h"
#include "plugin/sumo/session.h"
#include "plugin/tracking/metrics.h"
#include "plugin/vehicle/vehicle_model.h"
#include "policy/learned/observation.h"

namespace ft::py_bind {

// libsumo holds one simulation per process: a second Env on it would silently share (and break) the first.
extern int g_libsumo_envs;

/// A float32 numpy array of `v`'s values.
pybind11::array_t<float> Float32(const Eigen::VectorXd& v);
std::uint64_t Seed(long long seed);
ObservationKind ParseObservation(const std::string& observation);
std::optional<VehicleModel::Kind> PlantArg(const std::optional<std::string>& plant);

/// A SUMO failure (an error of SUMO's, or its process gone: killed, or aborted by one of its assertions
/// over TraCI) loses what was driving; the owner's next reset() starts SUMO again instead of being lost.
template <typename F>
void GuardSumo(F&& work, bool* failed, const char* lost) {
  try {
    work();
  } catch (const RuntimeFailure& e) {
    *failed = true;
    throw RuntimeFailure(std::string(e.what()) + " (" + lost + "; reset() starts SUMO again)");
  }
}

/// An Env's share of this process's one libsumo simulation, counted in g_libsumo_envs: taken once the Env
/// has started it, given back when the Env closes.
class LibsumoHold {
 public:
  void Take() {
    if (!held_) ++g_libsumo_envs;
    held_ = true;
  }
  void Release() {
    if (held_) --g_libsumo_envs;
    held_ = false;
  }

 private:
  bool held_ = false;
};

/// Ends a session whose SUMO failed: there is nothing left to close.
void DropFailedSession(std::unique_ptr<Session>* session);
/// An Env's close: a session whose SUMO failed is dropped, a working one closed (its errors reported).
void EndSession(std::unique_ptr<Session>* session, bool failed);
pybind11::dict MetricsDict(const Metrics& m);

}  // namespace ft::py_bind
