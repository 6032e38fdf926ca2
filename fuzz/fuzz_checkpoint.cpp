// Checkpoints and policy files. The first byte chooses whether the harness repairs the FNV-1a checksum
// after the fuzzer's edit, so the parser behind the checksum gets explored too, not only the rejection.
#include <cstring>
#include <string>

#include "fuzz/fuzz_util.h"
#include "policy/common/errors.h"
#include "policy/learning/checkpoint_io.h"
#include "policy/learning/ddpg.h"
#include "policy/learning/ppo.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  if (size < 1) return 0;
  std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  if ((data[0] & 1) && bytes.size() >= 8) {
    const std::uint64_t sum = ft::Fnv1a(bytes.data(), bytes.size() - 8);
    std::memcpy(&bytes[bytes.size() - 8], &sum, 8);
  }
  const auto path = ft::fuzz::Write("ckpt/fuzz.ckpt", bytes);
  const int obs = (data[0] & 2) ? 24 : 17;  // the Frenet and Cartesian observations
  try {
    (void)ft::Ddpg::FromCheckpoint(path, obs, 1);
  } catch (const ft::InputError&) {
  }
  try {
    (void)ft::Ppo::FromCheckpoint(path, obs, 1);
  } catch (const ft::InputError&) {
  }
  return 0;
}
