// Training configs (and the scenarios they name): load or InputError, nothing else.
#include "fuzz/fuzz_util.h"
#include "plugin/app/train.h"
#include "policy/common/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const auto path = ft::fuzz::Write("policy/models/fuzz.yaml", data, size);
  try {
    ft::CheckTrainConfig(path.string());
  } catch (const ft::InputError&) {
  }
  return 0;
}
