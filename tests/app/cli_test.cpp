// The command line as users and scripts meet it: names, help, exit codes and one-line errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/progress.h"
#include "tests/common/test_util.h"

namespace ft::test {
namespace {

const char* const kSubcommands[] = {"run", "eval", "train", "replay", "test", "frenet", "bench", "scenario", "tune",
                                    "reference", "identify"};

TEST(Cli, VersionNamesProjectSumoAndBuildType) {
  const CommandResult r = RunFrenettrack("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("frenettrack 0."), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("built against SUMO " FT_BUILT_SUMO_VERSION "\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(std::string("build type ") + FT_BUILD_TYPE), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("parallel train (MPI): "), std::string::npos) << r.out;
}

TEST(Cli, HelpListsEverySubcommand) {
  const CommandResult r = RunFrenettrack("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* sub : kSubcommands) EXPECT_NE(r.out.find(std::string("  ") + sub), std::string::npos) << sub;
}

TEST(Cli, EverySubcommandHasHelp) {
  for (const char* sub : kSubcommands) {
    const CommandResult r = RunFrenettrack(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find(std::string("Usage: frenettrack ") + sub), std::string::npos) << r.out;
  }
}

void ExpectUsageError(const std::string& args, const std::string& needle) {
  const CommandResult r = RunFrenettrack(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_EQ(LineCount(r.err), 1) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
  EXPECT_TRUE(r.out.empty()) << args << "\n" << r.out;
}

TEST(Cli, NoSubcommandIsUsageError) { ExpectUsageError("", "A subcommand is required"); }

TEST(Cli, UnknownFlagIsUsageError) {
  ExpectUsageError("run --no-such-flag", "frenettrack run: error:");
  ExpectUsageError("--no-such-flag", "--no-such-flag");
}

TEST(Cli, MissingArgumentsAreUsageErrors) {
  ExpectUsageError("train", "config is required");
  ExpectUsageError("train cfg.yaml", "--out is required");
  ExpectUsageError("frenet --input a.csv --output b.csv", "--scenario is required");
  ExpectUsageError("run --seed", "--seed");
}

TEST(Cli, BadValuesAreUsageErrors) {
  ExpectUsageError("run --backend carla", "--backend");
  ExpectUsageError("run --seed -3", "--seed");
  ExpectUsageError("bench teleport", "kind");
  ExpectUsageError("run /no/such/scenario.yaml", "/no/such/scenario.yaml");
}

TEST(Cli, EvalAndBenchArgumentErrors) {
  const std::string scenario = (SourceDir() / "scenarios/default.yaml").string();
  ExpectUsageError("eval --scenarios /no/such.yaml --controllers pure_pursuit", "/no/such.yaml");
  ExpectUsageError("eval --scenarios " + scenario + " --controllers bang_bang", "unknown controller 'bang_bang'");
  ExpectUsageError("eval --scenarios " + scenario + " --controllers td3 --policy /no/such.policy", "/no/such.policy: checkpoint not found");
  ExpectUsageError("bench frenet --length 5", "--length");
  // One option set serves every benchmark: each takes only its own.
  ExpectUsageError("bench frenet --tune", "bench frenet: --tune is not an option of bench frenet (it is one of bench track)");
  ExpectUsageError("bench ddpg --traffic 10", "bench ddpg: --traffic is not an option of bench ddpg (it is one of bench cosim)");
  ExpectUsageError("bench cosim --egos 2 --episodes 300", "--episodes is not an option of bench cosim (it is one of bench soak)");
}

TEST(Cli, RunRefusesFlagsItCannotHonourYet) {
  ExpectUsageError("run --controller td3 --policy /no/such.policy", "/no/such.policy: checkpoint not found");
  ExpectUsageError("run --controller mpc --policy x.policy", "mpc is a classic controller");
  ExpectUsageError("run --controller bang_bang", "unknown controller 'bang_bang'");
  ExpectUsageError("run --gui --backend libsumo", "--gui needs --backend traci");
}

TEST(Cli, BadScenarioIsOneLineNamingFileAndKey) {
  TempDir dir;
  const auto file = dir.Write("bad.yaml", "net: missing.net.xml\nego: {route: [e1]}\n");
  const CommandResult r = RunFrenettrack("run " + file.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(LineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(file.string() + ": net: file not found"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ft::test

namespace ft::test {
namespace {

TEST(CliBench, FrenetWritesTheInterfaceFields) {
  TempDir dir;
  const auto json = dir.path() / "frenet.json";
  const CommandResult r = RunFrenettrack("bench frenet --length 500 --queries 2000 --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key : {"ns_per_query_warm", "ns_per_query_cold", "reference_length_m"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_GT(j[key].get<double>(), 0.0) << key;
  }
  EXPECT_NEAR(j["reference_length_m"].get<double>(), 500.0, 150.0);
  EXPECT_NE(r.out.find("warm"), std::string::npos);
}

}  // namespace
}  // namespace ft::test

namespace ft::test {
namespace {

std::vector<std::vector<double>> ReadCsv(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST(CliFrenet, ForwardThenInverseRoundTrips) {
  TempDir dir;
  const std::string scenario = (SourceDir() / "scenarios/default.yaml").string();
  // Points near the route's lane, with headings along the road.
  const auto in = dir.Write("in.csv", "x,y,heading,v\n50,-4.0,0.0,15\n150,-6.5,0.01,15\n300,70,0.9,12\n");
  const auto frenet = dir.path() / "frenet.csv";
  CommandResult r = RunFrenettrack("frenet --scenario " + scenario + " --input " + in.string() + " --output " +
                                   frenet.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto f = ReadCsv(frenet);
  ASSERT_EQ(f.size(), 3u);
  // Back: s, l -> x, y.
  std::string back_in = "s,l\n";
  for (const auto& row : f) back_in += std::to_string(row[0]) + "," + std::to_string(row[1]) + "\n";
  const auto inv_in = dir.Write("inv.csv", back_in);
  const auto back = dir.path() / "back.csv";
  r = RunFrenettrack("frenet --inverse --scenario " + scenario + " --input " + inv_in.string() + " --output " +
                     back.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto b = ReadCsv(back);
  const double xs[] = {50, 150, 300}, ys[] = {-4.0, -6.5, 70};
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(b[i][0], xs[i], 1e-5) << i;
    EXPECT_NEAR(b[i][1], ys[i], 1e-5) << i;
  }
  // The first point: 1.25 m left of lane 0's centre (y = -5.25) on the straight.
  EXPECT_NEAR(f[0][1], 1.25, 1e-3);
  EXPECT_NEAR(f[0][2], 15.0, 1e-3);  // s_dot = v on a straight, heading aligned
}

TEST(CliFrenet, BadCsvIsOneLineErrorAndWritesNothing) {
  TempDir dir;
  const std::string scenario = (SourceDir() / "scenarios/default.yaml").string();
  const auto out = dir.path() / "out.csv";
  for (const std::string& text : {std::string("x,y\n1,abc\n"), std::string("1\n"), std::string("1,2,3,4,5,6\n"),
                                  std::string("1,nan\n")}) {
    const auto in = dir.Write("bad.csv", text);
    const CommandResult r = RunFrenettrack("frenet --scenario " + scenario + " --input " + in.string() +
                                           " --output " + out.string());
    EXPECT_EQ(r.exit_code, 2) << text;
    EXPECT_EQ(LineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(in.string() + ": line"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << text;
  }
}

}  // namespace
}  // namespace ft::test

namespace ft::test {
namespace {

// `reference` measures each scenario's reference without SUMO; its JSON rows hold what it printed.
TEST(CliReference, MeasuresEachRouteAndWritesJson) {
  TempDir dir;
  const auto scenario = dir.Write("a10.yaml", "net: /usr/share/sumo/tools/game/A10KW/osm.net.xml\n"
                                              "ego:\n  route: {random: {min_length: 1000}}\n");
  const auto json = dir.path() / "ref.json";
  const CommandResult r = RunFrenettrack("reference " + scenario.string() + " --seeds 3 --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json rows = nlohmann::json::parse(ReadFile(json));
  ASSERT_EQ(rows.size(), 3u);
  for (size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k]["seed"], k + 1);
    EXPECT_GT(rows[k]["length_m"].get<double>(), 1000.0);
    EXPECT_GE(rows[k]["dkappa_max"].get<double>(), rows[k]["dkappa_p99"].get<double>());
    EXPECT_GT(rows[k]["kappa_max"].get<double>(), 0.0);
    EXPECT_GE(rows[k]["lane_deviation_max_m"].get<double>(), 0.0);
  }
  EXPECT_NE(r.out.find("dkappa_p99"), std::string::npos) << r.out;
  const CommandResult bad = RunFrenettrack("reference " + (dir.path() / "none.yaml").string() + " --json " +
                                           (dir.path() / "x.json").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_EQ(LineCount(bad.err), 1) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x.json"));
}

}  // namespace
}  // namespace ft::test

namespace ft {
namespace {

TEST(ProgressLine, SaysDoneOfTotalFailuresElapsedAndETA) {
  const ProgressLine eval("eval", "runs", 360, false, "failed", false);
  EXPECT_EQ(eval.Text(0, 0, 0.4), "eval: 0/360 runs, 0 failed, 0s");
  EXPECT_EQ(eval.Text(36, 2, 65), "eval: 36/360 runs, 2 failed, 1m05s, ETA 9m45s");
  EXPECT_EQ(eval.Text(360, 2, 650), "eval: 360/360 runs, 2 failed, 10m50s");
  const ProgressLine tune("tune mpc", "trials", 49, true, "runs failed", false);
  EXPECT_EQ(tune.Text(7, 0, 70), "tune mpc: 7/49 trials at most, 0 runs failed, 1m10s, ETA at most 7m00s");
}

TEST(ProgressLine, WritesNothingWhenStderrIsNotATerminal) {
  testing::internal::CaptureStderr();
  {
    ProgressLine line("eval", "runs", 3, false, "failed", false);
    line.Update(1, 0);
    line.Finish();
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  testing::internal::CaptureStderr();
  {
    ProgressLine line("eval", "runs", 3, false, "failed", true);
    line.Update(1, 0);
  }
  const std::string shown = testing::internal::GetCapturedStderr();
  EXPECT_NE(shown.find("\reval: 1/3 runs, 0 failed, "), std::string::npos) << shown;
  EXPECT_EQ(shown.substr(shown.size() - 4), "\r\033[K");  // cleared at the end
}

}  // namespace
}  // namespace ft
