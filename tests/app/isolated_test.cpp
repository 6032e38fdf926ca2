// RunIsolated: what the child returns, throws or dies of reaches the parent, and the parent goes on.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "plugin/app/isolated.h"
#include "policy/common/errors.h"

namespace ft {
namespace {

TEST(Isolated, ReturnsTheChildsResultAndLeavesTheParentsStateAlone) {
  int counter = 1;
  const IsolatedOutcome r = RunIsolated([&] {
    counter = 99;  // the child's copy
    return std::string(3 << 20, 'x') + "end";  // more than a pipe holds: read while the child writes
  });
  ASSERT_TRUE(r.ok) << r.Describe();
  EXPECT_EQ(r.payload.size(), (3u << 20) + 3);
  EXPECT_EQ(r.payload.substr(r.payload.size() - 3), "end");
  EXPECT_EQ(counter, 1);
  EXPECT_TRUE(RunIsolated([] { return std::string(); }).ok);  // an empty result is a result
}

TEST(Isolated, ACrashIsReportedAndTheNextRunStillWorks) {
  const IsolatedOutcome crash = RunIsolated([]() -> std::string { std::abort(); });
  EXPECT_FALSE(crash.ok);
  EXPECT_EQ(crash.signal, SIGABRT);
  EXPECT_TRUE(crash.payload.empty());
  EXPECT_NE(crash.Describe().find("signal 6"), std::string::npos) << crash.Describe();
  const IsolatedOutcome after = RunIsolated([] { return std::string("fine"); });
  ASSERT_TRUE(after.ok);
  EXPECT_EQ(after.payload, "fine");
}

// A child that dies leaves its temporary files behind (no destructor runs): the parent removes ours,
// which carry the pid that made them, and only the child's.
TEST(Isolated, TheChildsTemporaryFilesAreRemovedEvenAfterACrash) {
  const auto tmp = std::filesystem::temp_directory_path();
  const auto mine = tmp / ("frenettrack-test-" + std::to_string(::getpid()) + "-0.tmp");
  std::ofstream(mine) << "the parent's";
  std::filesystem::path childs;
  const IsolatedOutcome r = RunIsolated([&]() -> std::string {
    const auto p = tmp / ("frenettrack-test-" + std::to_string(::getpid()) + "-0.tmp");
    std::ofstream(p) << "the child's";
    std::filesystem::create_directory(tmp / ("frenettrack-dir-" + std::to_string(::getpid()) + "-1"));
    std::abort();
  });
  EXPECT_EQ(r.signal, SIGABRT);
  for (const auto& e : std::filesystem::directory_iterator(tmp)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("frenettrack-test-", 0) == 0 || name.rfind("frenettrack-dir-", 0) == 0) {
      EXPECT_EQ(e.path(), mine) << "left behind: " << name;
    }
  }
  EXPECT_TRUE(std::filesystem::exists(mine));
  std::filesystem::remove(mine);
}

TEST(Isolated, TheChildsErrorsAreThrownAgainWithTheirTypeAndMessage) {
  try {
    RunIsolated([]() -> std::string { throw InputError("a.yaml: speed: expected > 0"); });
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "a.yaml: speed: expected > 0");
  }
  try {
    RunIsolated([]() -> std::string { throw RuntimeFailure("sumo: gone"); });
    ADD_FAILURE() << "no exception";
  } catch (const RuntimeFailure& e) {
    EXPECT_STREQ(e.what(), "sumo: gone");
  }
}

}  // namespace
}  // namespace ft
