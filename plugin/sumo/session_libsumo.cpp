#include <libsumo/libsumo.h>

#include "plugin/sumo/session.h"

namespace api = libsumo;
namespace ft {
namespace {
constexpr Backend kBackend = Backend::kLibsumo;
}
}  // namespace ft

#include "plugin/sumo/session_impl.inc"

namespace ft {

std::unique_ptr<Session> CreateLibsumoSession(const SessionOptions& options) {
  return std::make_unique<SessionImpl>(options);
}

}  // namespace ft
