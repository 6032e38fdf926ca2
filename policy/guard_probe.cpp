// Never built by default: the test Layering.PolicyCannotIncludePlugin builds it and expects this include
// to stop the compile, as it would in any policy/ source.
#include "plugin/geometry/frenet.h"
