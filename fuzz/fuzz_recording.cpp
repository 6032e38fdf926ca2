// Recording folders: the input is the four files joined by "\n#FILE\n" (scenario.json, trajectory.csv,
// fcd.xml, metrics.json); missing parts are missing files. Load or InputError, nothing else.
#include <string>

#include "fuzz/fuzz_util.h"
#include "plugin/app/recording.h"
#include "policy/common/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const char* names[] = {"scenario.json", "trajectory.csv", "fcd.xml", "metrics.json"};
  const std::string sep = "\n#FILE\n";
  const std::filesystem::path dir = ft::fuzz::Workspace() / "recording";
  size_t at = 0;
  for (const char* name : names) {
    std::error_code ec;
    std::filesystem::remove(dir / name, ec);
    if (at == std::string::npos) continue;
    const size_t next = input.find(sep, at);
    ft::fuzz::Write(std::string("recording/") + name, input.substr(at, next == std::string::npos ? next : next - at));
    at = next == std::string::npos ? next : next + sep.size();
  }
  try {
    (void)ft::LoadRecording(dir);
  } catch (const ft::InputError&) {
  }
  return 0;
}
