// RunIsolated: what the child returns, throws or dies of reaches the parent, and the parent goes on.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "common/errors.h"
#include "plugin/isolation/isolated.h"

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

// A child that dies leaves its temporary files behind (no destructor runs): it makes them in a TMPDIR of
// its own, which the parent removes, and the parent's own files stay.
TEST(Isolated, TheChildsTemporaryFilesAreRemovedEvenAfterACrash) {
  const auto tmp = std::filesystem::temp_directory_path();
  const auto mine = tmp / ("frenettrack-test-" + std::to_string(::getpid()) + "-0.tmp");
  std::ofstream(mine) << "the parent's";
  const auto where = tmp / ("frenettrack-test-" + std::to_string(::getpid()) + "-where.txt");
  const IsolatedOutcome r = RunIsolated([&]() -> std::string {
    const auto child_tmp = std::filesystem::temp_directory_path();  // where our code makes its files
    std::ofstream(where) << child_tmp.string();
    std::ofstream(child_tmp / ("frenettrack-test-" + std::to_string(::getpid()) + "-0.tmp")) << "the child's";
    std::filesystem::create_directory(child_tmp / ("frenettrack-dir-" + std::to_string(::getpid()) + "-1"));
    std::abort();
  });
  EXPECT_EQ(r.signal, SIGABRT);
  std::string child_tmp;
  std::getline(std::ifstream(where), child_tmp);
  std::filesystem::remove(where);
  ASSERT_FALSE(child_tmp.empty());
  EXPECT_NE(std::filesystem::path(child_tmp), tmp);
  EXPECT_FALSE(std::filesystem::exists(child_tmp)) << "left behind: " << child_tmp;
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

// Pieces run at once, and what is made of them follows submission order, not the order they end in.
TEST(IsolatedPool, RunsPiecesAtOnceAndKeepsTheirOutcomesInSubmissionOrder) {
  const auto flag = std::filesystem::temp_directory_path() / ("frenettrack-pool-" + std::to_string(::getpid()) + ".flag");
  std::filesystem::remove(flag);
  std::vector<size_t> ended;
  // The parent marks the second's end, so the first can end after it whatever the scheduler does.
  IsolatedPool pool(2, [&](size_t i, const IsolatedOutcome&) {
    ended.push_back(i);
    if (i == 1) std::ofstream(flag) << "second ended";
  });
  // The first waits (up to 20 s) for the second to have ended: only two at once can end both.
  pool.Submit([&] {
    for (int i = 0; i < 2000 && !std::filesystem::exists(flag); ++i) ::usleep(10000);
    return std::string(std::filesystem::exists(flag) ? "first, after the second" : "first, alone");
  });
  pool.Submit([] { return std::string("second"); });
  const std::vector<IsolatedOutcome> out = pool.Wait();
  std::filesystem::remove(flag);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].payload, "first, after the second");
  EXPECT_EQ(out[1].payload, "second");
  EXPECT_EQ(ended, (std::vector<size_t>{1, 0}));
}

TEST(IsolatedPool, EachPieceSeesThisProcessAsItWasWhenSubmitted) {
  IsolatedPool pool(2);
  int value = 0;
  for (int k = 0; k < 5; ++k) {
    value = k * k;
    pool.Submit([&] { return std::to_string(value); });
  }
  const std::vector<IsolatedOutcome> out = pool.Wait();
  ASSERT_EQ(out.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(out[k].payload, std::to_string(k * k));
}

// A crash costs its piece only; an error is thrown once the others have ended, the first by index.
TEST(IsolatedPool, ACrashCostsItsPieceAndAnErrorIsThrownWithItsTypeAndMessage) {
  {
    IsolatedPool pool(2);
    pool.Submit([] { return std::string("a"); });
    pool.Submit([]() -> std::string { std::abort(); });
    pool.Submit([] { return std::string("c"); });
    const std::vector<IsolatedOutcome> out = pool.Wait();
    ASSERT_EQ(out.size(), 3u);
    EXPECT_EQ(out[0].payload, "a");
    EXPECT_TRUE(out[1].crashed());
    EXPECT_FALSE(out[1].ok);
    EXPECT_EQ(out[2].payload, "c");
  }
  const auto done = std::filesystem::temp_directory_path() / ("frenettrack-pool-" + std::to_string(::getpid()) + ".done");
  std::filesystem::remove(done);
  IsolatedPool pool(3);
  pool.Submit([&] {
    ::usleep(200000);
    std::ofstream(done) << "ended";
    return std::string("slow");
  });
  pool.Submit([]() -> std::string { throw InputError("b.yaml: seed: expected an integer"); });
  pool.Submit([]() -> std::string { throw RuntimeFailure("sumo: gone"); });
  try {
    pool.Wait();
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "b.yaml: seed: expected an integer");
  }
  EXPECT_TRUE(std::filesystem::exists(done)) << "thrown before the slow piece ended";
  std::filesystem::remove(done);
}

}  // namespace
}  // namespace ft
