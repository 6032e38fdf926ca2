// libFuzzer entry point for FuzzTrainConfig (fuzz/targets.h says what it checks).
#include "fuzz/targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) { return ft::fuzz::FuzzTrainConfig(data, size); }
