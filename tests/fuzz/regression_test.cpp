// Every seed of the fuzz corpus and every input a fuzzer once failed on (tests/fuzz/regressions/<target>/),
// through the same targets libFuzzer drives: each must return normally. In the sanitized build (which
// CI runs) an out-of-range conversion or overflow they once triggered would also be reported again.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <map>

#include "tests/common/test_util.h"
#include "tests/fuzz/targets.h"

namespace ft::test {
namespace {

const std::map<std::string, std::function<int(const std::uint8_t*, size_t)>> kTargets = {
    {"scenario", fuzz::FuzzScenario},   {"train_config", fuzz::FuzzTrainConfig}, {"checkpoint", fuzz::FuzzCheckpoint},
    {"recording", fuzz::FuzzRecording}, {"frenet_csv", fuzz::FuzzFrenetCsv},
};

int Replay(const std::string& target, const std::filesystem::path& folder) {
  int files = 0;
  if (!std::filesystem::is_directory(folder)) return 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().filename().string()[0] == '.') continue;  // .keep
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(kTargets.at(target)(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
    ++files;
  }
  return files;
}

TEST(FuzzRegression, CorpusAndPastFindingsLoadOrAreRefusedCleanly) {
  int corpus = 0, findings = 0;
  for (const auto& [target, fn] : kTargets) {
    const int seeds = Replay(target, SourceDir() / "tests/fuzz/corpus" / target);
    EXPECT_GT(seeds, 0) << target << ": no seed corpus";
    corpus += seeds;
    findings += Replay(target, SourceDir() / "tests/fuzz/regressions" / target);
  }
  EXPECT_GE(findings, 5);  // the findings so far (checkpoint, recording, frenet_csv, train_config x2)
  std::printf("replayed %d corpus seeds and %d past findings\n", corpus, findings);
}

}  // namespace
}  // namespace ft::test
