#include <libsumo/libtraci.h>

#include "plugin/sumo/session.h"

namespace api = libtraci;
namespace ft {
namespace {
constexpr Backend kBackend = Backend::kTraci;
}
}  // namespace ft

#define FT_SESSION_TRACI 1
#include "plugin/sumo/session_impl.inc"

namespace ft {

std::unique_ptr<Session> CreateTraciSession(const SessionOptions& options) {
  return std::make_unique<SessionImpl>(options);
}

}  // namespace ft
