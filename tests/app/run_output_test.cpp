// What a normal `run` prints: SUMO's warnings counted by kind in the summary, their full text only in
// --sumo-log (and the recording), streamed with --verbose.
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "plugin/sumo/sumo_log.h"
#include "tests/common/test_util.h"

namespace ft {
namespace {

using ::ft::test::CommandResult;
using ::ft::test::ReadFile;
using ::ft::test::RunCommand;
using ::ft::test::RunFrenettrack;
using ::ft::test::SourceDir;
using ::ft::test::TempDir;

TEST(WarningKind, NamesWhatHappenedWithoutIdsNumbersOrPlace) {
  // SUMO 1.15's own lines (from runs on the bundled and corpus nets).
  const std::pair<const char*, const char*> cases[] = {
      {"Vehicle 'ego' performs emergency braking on lane 'b13[1]_0' with decel=27.13, wished=4.50, severity=5.03, time=0.10.",
       "performs emergency braking"},
      {"Vehicle 'bg30'; junction collision with vehicle 'bg50', lane=':a13_2_0', gap=-1.00', latGap=0.00, time=4.80 stage=move.",
       "junction collision with vehicle"},
      {"Teleporting vehicle 'bg7'; waited too long (yield), lane='e2_0', time=100.00.",
       "Teleporting vehicle: waited too long (yield)"},
      {"Teleporting vehicle 'bg8'; waited too long (jam), lane='e2_0', time=101.00.",
       "Teleporting vehicle: waited too long (jam)"},
      {"Vehicle 'bg7' ends teleporting on edge 'e3', time=110.00.", "ends teleporting"},
      {"Vehicle 'bg9' teleports beyond arrival edge 'e4', time=120.00.", "teleports beyond arrival edge"},
      {"12345", "other"},
  };
  for (const auto& [line, kind] : cases) EXPECT_EQ(WarningKind(line), kind) << line;
  EXPECT_EQ(WarningKind("Vehicle 'a' performs emergency braking on lane 'x' with decel=1"),
            WarningKind("Vehicle 'b' performs emergency braking on lane 'y' with decel=2"));
}

// A fork driving its own SUMO beside its maker (eval --jobs) must not write its maker's log.
TEST(SumoLog, AForkWritesALogOfItsOwnAndTheMakerKeepsItsFile) {
  SumoLog made_here(std::filesystem::path{});
  const std::filesystem::path mine = made_here.path();
  made_here.Restart();
  EXPECT_EQ(made_here.path(), mine);
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    made_here.Restart();
    const std::string p = made_here.path().string();
    const bool written = ::write(fds[1], p.data(), p.size()) == static_cast<ssize_t>(p.size());
    ::_exit(written ? 0 : 1);
  }
  ::close(fds[1]);
  char buf[1024];
  const ssize_t n = ::read(fds[0], buf, sizeof buf);
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_GT(n, 0);
  const std::string childs(buf, static_cast<size_t>(n));
  EXPECT_NE(childs, mine.string());
  EXPECT_NE(childs.find(std::to_string(pid)), std::string::npos) << childs;  // named by the fork's pid
  std::filesystem::remove(childs);
  made_here.Restart();
  EXPECT_EQ(made_here.path(), mine);
}

int WarningLines(const std::string& text) {
  int n = 0;
  for (size_t at = text.find("Warning: "); at != std::string::npos; at = text.find("Warning: ", at + 1)) ++n;
  return n;
}

// acosta (a real Bologna net) with pure pursuit: SUMO warns a few times (junction collisions of the
// background traffic), the same each time for the same seed.
const std::string kScenario = (SourceDir() / "scenarios/corpus/acosta.yaml").string();

TEST(RunOutput, WarningsAreCountedByKindAndKeptInFullInTheLog) {
  TempDir dir;
  const auto log = dir.path() / "sumo.log", json = dir.path() / "m.json", rec = dir.path() / "rec";
  const CommandResult r = RunFrenettrack("run " + kScenario + " --controller pure_pursuit --sumo-log " + log.string() +
                                         " --json " + json.string() + " --record " + rec.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(WarningLines(r.err), 0) << r.err;
  EXPECT_EQ(WarningLines(r.out), 0) << r.out;
  const std::string full = ReadFile(log);
  const int n = WarningLines(full);
  ASSERT_GT(n, 0) << "the scenario no longer makes SUMO warn: pick another for this test";
  const auto m = nlohmann::json::parse(ReadFile(json));
  EXPECT_EQ(m["sumo_warnings"].get<int>(), n);
  long by_kind = 0;
  for (const auto& [kind, count] : m["sumo_warning_kinds"].items()) {
    by_kind += count.get<long>();
    EXPECT_NE(r.out.find(std::to_string(count.get<long>()) + " " + kind), std::string::npos) << kind << "\n" << r.out;
  }
  EXPECT_EQ(by_kind, n);
  // The traffic's own troubles, counted from the same log.
  const auto lines_with = [&](const std::string& what) {
    long k = 0;
    for (size_t at = full.find(what); at != std::string::npos; at = full.find(what, at + 1)) ++k;
    return k;
  };
  EXPECT_EQ(m["sumo_teleports"].get<long>(), lines_with("Teleporting vehicle"));
  EXPECT_EQ(m["sumo_junction_collisions"].get<long>(), lines_with("junction collision with vehicle"));
  EXPECT_GT(m["background_vehicles"].get<long>(), 0);  // acosta's traffic: {density: 2}
  // The summary names the SUMO that ran (the one this build links) before its warnings.
  EXPECT_NE(r.out.find("sumo       SUMO " FT_BUILT_SUMO_VERSION "; " + std::to_string(n) + " warning"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("the full text in " + log.string()), std::string::npos) << r.out;
  EXPECT_EQ(ReadFile(rec / "sumo.log"), full);  // the recording keeps a copy
  EXPECT_EQ(nlohmann::json::parse(ReadFile(rec / "metrics.json"))["sumo_warnings"].get<int>(), n);
}

TEST(RunOutput, VerboseStreamsTheWarnings) {
  const CommandResult quiet = RunFrenettrack("run " + kScenario + " --controller pure_pursuit");
  const CommandResult loud = RunFrenettrack("run " + kScenario + " --controller pure_pursuit --verbose");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  ASSERT_EQ(loud.exit_code, 0) << loud.err;
  EXPECT_EQ(WarningLines(quiet.err), 0) << quiet.err;
  EXPECT_GT(WarningLines(loud.err), 0) << loud.err;
  EXPECT_NE(quiet.out.find("the full text with --sumo-log FILE or --verbose"), std::string::npos) << quiet.out;
}

TEST(RunOutput, SumoLogInAMissingFolderIsAUsageError) {
  TempDir dir;
  const auto log = dir.path() / "no" / "such" / "sumo.log";
  const CommandResult r = RunFrenettrack("run --controller mpc --sumo-log " + log.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(::ft::test::LineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--sumo-log " + log.string()), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(log.parent_path()));
  for (const std::string& bad : {dir.path().string(), std::string("/proc/frenettrack-no.log")}) {
    const CommandResult b = RunFrenettrack("run --controller mpc --sumo-log " + bad);
    EXPECT_EQ(b.exit_code, 2) << bad << ": " << b.err;
    EXPECT_EQ(::ft::test::LineCount(b.err), 1) << b.err;
    EXPECT_NE(b.err.find("--sumo-log " + bad + ": expected a file that can be written"), std::string::npos) << b.err;
  }
}

TEST(RunOutput, ATd3PolicyIsRefusedAsDdpg) {
  const CommandResult r =
      RunFrenettrack("run --controller ddpg --policy " + (SourceDir() / "policy/models/td3_frenet.policy").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("a td3 policy, expected a ddpg one"), std::string::npos) << r.err;
}

// SUMO 1.15 aborts on one of its own assertions on the DRT net of sumo-tools (docs/real-networks.md, Real road
// networks): `run` then fails with an error naming it, exit 3, and leaves no recording, metrics or
// temporary file (its TMPDIR is the test's, to count them). Later SUMO releases have no assertions: there
// the session aborts the same way at a given step (FRENETTRACK_TEST_SUMO_ABORT).
TEST(RunOutput, ASumoAbortIsAnErrorAndLeavesNothingBehind) {
  const bool sumo_asserts = std::string(FT_BUILT_SUMO_VERSION).rfind("1.15.", 0) == 0;
  const std::filesystem::path net = "/usr/share/sumo/tools/game/DRT/osm.net.xml";
  ASSERT_TRUE(std::filesystem::exists(net)) << "sumo-tools is installed by scripts/setup.sh";
  TempDir dir;
  const auto tmp = dir.path() / "tmp", rec = dir.path() / "rec", json = dir.path() / "m.json";
  std::filesystem::create_directories(tmp);
  const auto scenario = dir.Write("drt.yaml", "net: " + net.string() +
                                                  "\nego: {plant: dynamic, route: {random: {min_length: 500}}, speed: 10}\n"
                                                  "traffic: {density: 2}\nseed: 1\n");
  const std::string env = "TMPDIR=" + tmp.string() + (sumo_asserts ? "" : " FRENETTRACK_TEST_SUMO_ABORT=300");
  const CommandResult r = RunCommand(env + " " + ::ft::test::FrenetTrackBinary() + " run " +
                                     scenario.string() + " --controller mpc --seed 7 --speed 20 --record " + rec.string() +
                                     " --json " + json.string());
  ASSERT_NE(r.err.find("Assertion"), std::string::npos) << "SUMO no longer aborts on this run: " << r.err;
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("run: SUMO ended the process (signal 6"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(rec));
  EXPECT_FALSE(std::filesystem::exists(json));
  EXPECT_TRUE(std::filesystem::is_empty(tmp)) << "left in TMPDIR: " << std::filesystem::directory_iterator(tmp)->path();
  // Into a recording folder that was there already: the folder stays, without the partial files SUMO began.
  std::filesystem::create_directories(rec);
  const CommandResult again = RunCommand(env + " " + ::ft::test::FrenetTrackBinary() + " run " +
                                         scenario.string() + " --controller mpc --seed 7 --speed 20 --record " + rec.string());
  EXPECT_EQ(again.exit_code, 3) << again.err;
  EXPECT_TRUE(std::filesystem::is_directory(rec));
  EXPECT_TRUE(std::filesystem::is_empty(rec));
  EXPECT_TRUE(std::filesystem::is_empty(tmp));
}

}  // namespace
}  // namespace ft
