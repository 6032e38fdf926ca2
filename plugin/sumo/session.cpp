#include "plugin/sumo/session.h"

#include "policy/common/errors.h"

namespace ft {

std::unique_ptr<Session> CreateLibsumoSession();

Backend ParseBackend(const std::string& name) {
  if (name == "libsumo") return Backend::kLibsumo;
  if (name == "traci") return Backend::kTraci;
  throw InputError("--backend: expected libsumo or traci, got '" + name + "'");
}

const char* BackendName(Backend backend) { return backend == Backend::kLibsumo ? "libsumo" : "traci"; }

std::unique_ptr<Session> CreateSession(Backend backend) {
  if (backend == Backend::kTraci) {
    throw InputError("--backend traci: the libtraci backend is not built yet; use --backend libsumo");
  }
  return CreateLibsumoSession();
}

}  // namespace ft
