// The command line as users and scripts meet it: names, help, exit codes and one-line errors.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/common/test_util.h"

namespace ft::test {
namespace {

const char* const kSubcommands[] = {"run", "eval", "train", "replay", "test", "frenet", "bench"};

TEST(Cli, VersionNamesProjectSumoAndBuildType) {
  const CommandResult r = RunFrenettrack("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("frenettrack 0."), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("SUMO 1.15"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("build type Release"), std::string::npos) << r.out;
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

TEST(Cli, UnbuiltSubcommandsSaySoAndExit2) {
  ExpectUsageError("eval --scenarios a.yaml --controllers pure_pursuit", "not built yet");
  ExpectUsageError("train cfg.yaml --out dir", "not built yet");
  ExpectUsageError("replay dir", "not built yet");
  ExpectUsageError("test scenarios/tests", "not built yet");
  ExpectUsageError("bench ddpg", "not built yet");
  ExpectUsageError("bench frenet --length 5", "--length");
}

TEST(Cli, RunRefusesFlagsItCannotHonourYet) {
  ExpectUsageError("run --controller stanley", "not built yet");
  ExpectUsageError("run --json out.json", "not built yet");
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
