#pragma once
// `frenettrack test PATH... [--junit FILE] [--jobs N]`: runs scenario files headless, each in its own
// `frenettrack run` process (libsumo holds one simulation per process), and checks their `criteria:`.

#include <string>
#include <vector>

namespace ft {

struct TestOptions {
  std::vector<std::string> paths;  ///< scenario files, or folders searched for *.yaml
  std::string junit;               ///< JUnit XML report, written atomically ("" = none)
  int jobs = 1;                    ///< scenarios run at once
  bool shield = false;             ///< every scenario runs with the safety shield on
};

/// Prints PASS/FAIL per criterion and returns the exit code: 0 all passed, 1 a criterion failed,
/// 3 a run failed. @throws InputError (exit 2) for bad paths or scenario files, before anything runs.
int RunScenarioTests(const TestOptions& options);

}  // namespace ft
