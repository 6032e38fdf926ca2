// Scenario files: any bytes either load or raise InputError (which the CLI turns into one line and exit 2).
// Anything else escaping (another exception type, a crash, a sanitizer report) is a finding.
#include "fuzz/fuzz_util.h"
#include "plugin/scenario/scenario.h"
#include "policy/common/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const auto path = ft::fuzz::Write("scenarios/fuzz.yaml", data, size);
  try {
    (void)ft::Scenario::Load(path);
  } catch (const ft::InputError&) {
  }
  return 0;
}
