#include "python/env_util.h"

#include <cmath>
#include <utility>

#include "plugin/scenario/metrics_json.h"

namespace py = pybind11;

namespace ft::py_bind {

int g_libsumo_envs = 0;

// A float32 numpy array of `v`'s values.
py::array_t<float> Float32(const Eigen::VectorXd& v) {
  py::array_t<float> a(v.size());
  float* p = a.mutable_data();
  for (Eigen::Index i = 0; i < v.size(); ++i) p[i] = static_cast<float>(v(i));
  return a;
}

std::uint64_t Seed(long long seed) {
  if (seed < 0) throw InputError("seed: expected a non-negative integer, got " + std::to_string(seed));
  return static_cast<std::uint64_t>(seed);
}

ObservationKind ParseObservation(const std::string& observation) {
  if (observation == "frenet") return ObservationKind::kFrenet;
  if (observation == "cartesian") return ObservationKind::kCartesian;
  throw InputError("observation: expected 'frenet' or 'cartesian', got '" + observation + "'");
}

std::optional<VehicleModel::Kind> PlantArg(const std::optional<std::string>& plant) {
  if (!plant) return std::nullopt;
  const std::optional<VehicleModel::Kind> kind = ParsePlant(*plant);
  if (!kind) throw InputError("plant: expected 'kinematic' or 'dynamic', got '" + *plant + "'");
  return kind;
}

// Ends a session whose SUMO failed: there is nothing left to close.
void DropFailedSession(std::unique_ptr<Session>* session) {
  if (!*session) return;
  try {
    (*session)->Close();
  } catch (const RuntimeFailure&) {
  }
  session->reset();
}

void EndSession(std::unique_ptr<Session>* session, bool failed) {
  if (failed) return DropFailedSession(session);
  std::unique_ptr<Session> ending = std::move(*session);
  if (ending) ending->Close();
}

py::dict MetricsDict(const Metrics& m) {
  return py::module_::import("json").attr("loads")(MetricsToJson(m).dump()).cast<py::dict>();
}

}  // namespace ft::py_bind
