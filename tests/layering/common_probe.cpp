// Must not compile: common/ is the ground floor and may include nothing of ours above it (a test).
#include "policy/control/tracking_state.h"
