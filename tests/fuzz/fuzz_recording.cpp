// libFuzzer entry point for FuzzRecording (tests/fuzz/targets.h says what it checks).
#include "tests/fuzz/targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) { return ft::fuzz::FuzzRecording(data, size); }
