#pragma once
// The fuzz targets, one per input format. Each takes any bytes and must return normally: the input loads
// or is refused with InputError (what the CLI turns into one line and exit 2). Another exception escaping,
// a crash, a hang or a sanitizer report is a finding. libFuzzer drives them (fuzz_*.cpp, FRENETTRACK_FUZZ);
// tests/fuzz/regression_test.cpp replays the corpus and every past finding through them in the normal build.

#include <cstddef>
#include <cstdint>

namespace ft::fuzz {

int FuzzScenario(const std::uint8_t* data, size_t size);     ///< a scenario file
int FuzzTrainConfig(const std::uint8_t* data, size_t size);  ///< a training config
int FuzzCheckpoint(const std::uint8_t* data, size_t size);   ///< checkpoints and policies (byte 0: options)
int FuzzRecording(const std::uint8_t* data, size_t size);    ///< a recording folder's files, joined
int FuzzFrenetCsv(const std::uint8_t* data, size_t size);    ///< the CSV of `frenet` (byte 0: direction)

}  // namespace ft::fuzz
