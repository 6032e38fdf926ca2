#pragma once
// The `frenettrack` command line. Exit codes: 0 success, 1 a completed run that failed its criteria,
// 2 bad input or usage (one line on stderr), 3 a runtime failure (SUMO died, I/O error).

#include "plugin/scenario/bundled.h"

namespace ft {

int RunCli(int argc, char** argv);

}  // namespace ft
