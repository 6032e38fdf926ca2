#include "plugin/sumo/session.h"

#include <csignal>

#include "common/errors.h"

namespace ft {

std::unique_ptr<Session> CreateLibsumoSession(const SessionOptions& options);
std::unique_ptr<Session> CreateTraciSession(const SessionOptions& options);

Backend ParseBackend(const std::string& name) {
  if (name == "libsumo") return Backend::kLibsumo;
  if (name == "traci") return Backend::kTraci;
  throw InputError("--backend: expected libsumo or traci, got '" + name + "'");
}

const char* BackendName(Backend backend) { return backend == Backend::kLibsumo ? "libsumo" : "traci"; }

bool RecoverFromDeadSumo(Session& session) {
  if (!session.SumoDied()) return false;
  try {
    session.Close();
  } catch (const RuntimeFailure&) {  // the socket's other end is gone: nothing to close cleanly
  }
  return true;
}

std::unique_ptr<Session> CreateSession(const SessionOptions& options) {
  if (options.backend == Backend::kLibsumo) {
    if (options.gui) throw InputError("--gui needs --backend traci (sumo-gui runs as its own process)");
    if (!options.server.empty()) throw InputError("--traci-server needs --backend traci");
    return CreateLibsumoSession(options);
  }
  // A server that dies closes the socket under us: report it as an error, do not die of SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  return CreateTraciSession(options);
}

}  // namespace ft
