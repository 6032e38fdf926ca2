// Never built by default: tests/CMakeLists.txt builds it and expects the pure-code guard to stop it.
#include <libsumo/libsumo.h>
