#include "tests/fuzz/targets.h"

#include <cstring>
#include <sstream>
#include <string>

#include "common/errors.h"
#include "plugin/app/frenet_csv.h"
#include "plugin/evaluation/recording.h"
#include "plugin/scenario/scenario.h"
#include "plugin/training/train.h"
#include "policy/learning/checkpoint_io.h"
#include "policy/learning/ddpg.h"
#include "policy/learning/ppo.h"
#include "tests/fuzz/fuzz_util.h"

namespace ft::fuzz {

// Scenario files: any bytes either load or raise InputError (which the CLI turns into one line and exit 2).
// Anything else escaping (another exception type, a crash, a sanitizer report) is a finding.
int FuzzScenario(const std::uint8_t* data, size_t size) {
  const auto path = Write("scenarios/fuzz.yaml", data, size);
  try {
    (void)ft::Scenario::Load(path);
  } catch (const InputError&) {
  }
  return 0;
}

// Training configs (and the scenarios they name): load or InputError, nothing else.
int FuzzTrainConfig(const std::uint8_t* data, size_t size) {
  const auto path = Write("policy/models/fuzz.yaml", data, size);
  try {
    CheckTrainConfig(path.string());
  } catch (const InputError&) {
  }
  return 0;
}

// Checkpoints and policy files. The first byte chooses whether the harness repairs the FNV-1a checksum
// after the fuzzer's edit, so the parser behind the checksum gets explored too, not only the rejection.
int FuzzCheckpoint(const std::uint8_t* data, size_t size) {
  if (size < 1) return 0;
  std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  if ((data[0] & 1) && bytes.size() >= 8) {
    const std::uint64_t sum = Fnv1a(bytes.data(), bytes.size() - 8);
    std::memcpy(&bytes[bytes.size() - 8], &sum, 8);
  }
  const auto path = Write("ckpt/fuzz.ckpt", bytes);
  const int obs = (data[0] & 2) ? 24 : 17;  // the Frenet and Cartesian observations
  try {
    (void)Ddpg::FromCheckpoint(path, obs, 1);
  } catch (const InputError&) {
  }
  try {
    (void)Ppo::FromCheckpoint(path, obs, 1);
  } catch (const InputError&) {
  }
  return 0;
}

// Recording folders: the input is the four files joined by "\n#FILE\n" (scenario.json, trajectory.csv,
// fcd.xml, metrics.json); missing parts are missing files. Load or InputError, nothing else.
int FuzzRecording(const std::uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const char* names[] = {"scenario.json", "trajectory.csv", "fcd.xml", "metrics.json"};
  const std::string sep = "\n#FILE\n";
  const std::filesystem::path dir = Workspace() / "recording";
  size_t at = 0;
  for (const char* name : names) {
    std::error_code ec;
    std::filesystem::remove(dir / name, ec);
    if (at == std::string::npos) continue;
    const size_t next = input.find(sep, at);
    Write(std::string("recording/") + name, input.substr(at, next == std::string::npos ? next : next - at));
    at = next == std::string::npos ? next : next + sep.size();
  }
  try {
    (void)ft::LoadRecording(dir);
  } catch (const InputError&) {
  }
  return 0;
}

// The CSV input of `frenettrack frenet`, against the default scenario's route. The first byte picks the
// direction (forward x,y[,heading,v,a] or inverse s,l[,l_prime]). Converts or raises InputError.
int FuzzFrenetCsv(const std::uint8_t* data, size_t size) {
  static const FrenetCsvReference reference(Workspace() / "scenarios/default.yaml");
  if (size < 1) return 0;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data + 1), size - 1));
  long rows = 0;
  try {
    (void)ConvertFrenetRows(reference, in, "fuzz.csv", (data[0] & 1) != 0, &rows);
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace ft::fuzz
