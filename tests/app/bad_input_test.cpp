// The bad-input catalogue: malformed scenarios, configs, checkpoints, recordings and CSVs, each through the
// command line as a user would give it. Every one must exit 2 with exactly one line on stderr that names
// the file and the problem, and leave no output behind (no recording folder, training folder or CSV).
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <functional>

#include "policy/learning/checkpoint_io.h"
#include "tests/common/test_util.h"

namespace ft::test {
namespace {

void WriteBytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << bytes;
}

struct Case {
  std::string name;
  // Writes what the case needs into the folder and returns the command's arguments.
  std::function<std::string(const TempDir&)> setup;
  std::string file;      // must appear in the message
  std::string problem;   // must appear in the message
  std::string no_output;  // a path (relative to the folder) that must not exist afterwards
};

std::string Net(const char* name) { return (SourceDir() / "networks" / name / (std::string(name) + ".net.xml")).string(); }

// A valid scenario on the S-curve with one line changed.
std::string Scenario(const std::string& replace_key = "", const std::string& with = "") {
  std::string s = "net: " + Net("s_curve") + "\n" + "ego:\n  route: [e1, e2, e3, e4]\n  lane: 0\n  depart_pos: 40.0\n" +
                  "  speed: 15.0\n  actuator: {lag: 0.2, delay: 0.1}\nstep_length: 0.1\nduration: 20\nseed: 1\n";
  if (!replace_key.empty()) {
    const size_t at = s.find(replace_key);
    EXPECT_NE(at, std::string::npos) << replace_key;
    const size_t end = s.find('\n', at);
    s.replace(at, end - at, with);
  }
  return s;
}

std::string RunScenario(const TempDir& d, const std::string& yaml) {
  return "run " + d.Write("bad.yaml", yaml).string() + " --controller mpc --record " + (d.path() / "rec").string();
}

std::string TrainConfig(const std::string& extra, const std::string& algorithm = "ddpg") {
  return "algorithm: " + algorithm + "\nscenarios: [" + (SourceDir() / "scenarios/default.yaml").string() +
         "]\nsteps: 1000\n" + extra;
}

std::string Train(const TempDir& d, const std::string& yaml) {
  return "train " + d.Write("bad.yaml", yaml).string() + " --out " + (d.path() / "out").string();
}

std::string Policy(const char* name) { return (SourceDir() / "policy/models" / name).string(); }

std::string RunPolicy(const TempDir& d, const std::string& controller, const std::string& bytes) {
  const auto p = d.path() / "bad.policy";
  WriteBytes(p, bytes);
  return "run " + (SourceDir() / "scenarios/default.yaml").string() + " --controller " + controller + " --policy " +
         p.string() + " --record " + (d.path() / "rec").string();
}

// A real recording (made once) that each recording case copies and breaks.
const std::filesystem::path& GoodRecording() {
  static TempDir dir;
  static const std::filesystem::path rec = [] {
    const auto scenario = dir.Write("short.yaml", Scenario("duration:", "duration: 3"));
    const CommandResult r = RunFrenettrack("run " + scenario.string() + " --controller mpc --record " +
                                           (dir.path() / "rec").string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return dir.path() / "rec";
  }();
  return rec;
}

std::string Replay(const TempDir& d, const std::function<void(const std::filesystem::path&)>& edit) {
  const auto rec = d.path() / "recording";
  std::filesystem::copy(GoodRecording(), rec);
  edit(rec);
  return "replay " + rec.string();
}

void ReplaceInFile(const std::filesystem::path& p, const std::string& from, const std::string& to) {
  std::string s = ReadFile(p);
  const size_t at = s.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
  WriteBytes(p, s);
}

std::string Frenet(const TempDir& d, const std::string& csv, bool inverse = false) {
  return "frenet --scenario " + (SourceDir() / "scenarios/default.yaml").string() + " --input " +
         d.Write("in.csv", csv).string() + " --output " + (d.path() / "out.csv").string() + (inverse ? " --inverse" : "");
}

// A scenario on acosta, an OpenStreetMap import of Bologna that ships with sumo-tools.
std::string Acosta(const std::string& route) {
  return "net: /usr/share/sumo/tools/sumolib/scenario/scenarios/RealWorld/acosta/acosta_buslanes.net.xml\n"
         "ego: {route: [" + route + "]}\n";
}

const Case kCases[] = {
    // Routes on a real net that no reference can follow.
    {"scenario: route with a U-turn",
     [](const TempDir& d) { return RunScenario(d, Acosta("\"43[1]\", \"134\", \"134b\", \"133\", \"31\"")); },
     "bad.yaml", "edge '134b' -> '133' is a U-turn", "rec"},
    {"scenario: corner too tight to ease",
     [](const TempDir& d) {
       return RunScenario(d, Acosta("\"10\", \"13\", \"104\", \"24\", \"22\", \"59\", \"53cd\", \"53[0]\", "
                                    "\"53[1][0]\", \"79\", \"74\", \"72[1]\""));
     },
     "bad.yaml", "drivable reference at edge '10'", "rec"},
    // Scenarios.
    {"scenario: not YAML", [](const TempDir& d) { return RunScenario(d, "net: [unclosed\n"); }, "bad.yaml", "", "rec"},
    {"scenario: file missing", [](const TempDir& d) { return "run " + (d.path() / "absent.yaml").string(); }, "absent.yaml",
     "", "rec"},
    {"scenario: missing net", [](const TempDir& d) { return RunScenario(d, Scenario("net:", "")); }, "bad.yaml", "net",
     "rec"},
    {"scenario: unknown key", [](const TempDir& d) { return RunScenario(d, Scenario() + "egoo: 1\n"); }, "bad.yaml",
     "egoo: unknown key", "rec"},
    {"scenario: a list as a key", [](const TempDir& d) { return RunScenario(d, Scenario() + "? [1, 2]\n: 3\n"); },
     "bad.yaml", "expected a key name", "rec"},
    {"scenario: wrong type", [](const TempDir& d) { return RunScenario(d, Scenario("duration:", "duration: abc")); },
     "bad.yaml", "duration", "rec"},
    {"scenario: time-to-teleport not a number",
     [](const TempDir& d) { return RunScenario(d, Scenario() + "sumo_args: [--time-to-teleport, soon]\n"); }, "bad.yaml",
     "sumo_args: --time-to-teleport expects seconds, got 'soon'", "rec"},
    {"scenario: negative step", [](const TempDir& d) { return RunScenario(d, Scenario("step_length:", "step_length: -0.1")); },
     "bad.yaml", "step_length", "rec"},
    {"scenario: NaN speed", [](const TempDir& d) { return RunScenario(d, Scenario("  speed:", "  speed: .nan")); },
     "bad.yaml", "speed", "rec"},
    {"scenario: unknown plant", [](const TempDir& d) { return RunScenario(d, Scenario("  speed:", "  plant: bicycle\n  speed: 15")); },
     "bad.yaml", "ego.plant: expected kinematic or dynamic, got 'bicycle'", "rec"},
    {"scenario: negative lag",
     [](const TempDir& d) { return RunScenario(d, Scenario("  actuator:", "  actuator: {lag: -1, delay: 0.1}")); },
     "bad.yaml", "lag", "rec"},
    {"scenario: net file missing",
     [](const TempDir& d) { return RunScenario(d, Scenario("net:", "net: nowhere.net.xml")); }, "nowhere.net.xml", "",
     "rec"},
    {"scenario: net not XML",
     [](const TempDir& d) {
       d.Write("junk.net.xml", "this is not xml <<<");
       return RunScenario(d, Scenario("net:", "net: junk.net.xml"));
     },
     "junk.net.xml", "", "rec"},
    {"scenario: empty net",
     [](const TempDir& d) {
       d.Write("empty.net.xml", "<?xml version=\"1.0\"?>\n<net version=\"1.9\"></net>\n");
       return RunScenario(d, Scenario("net:", "net: empty.net.xml"));
     },
     "empty.net.xml", "no edges", "rec"},
    {"scenario: route edge not in the net",
     [](const TempDir& d) { return RunScenario(d, Scenario("  route:", "  route: [e1, zz9]")); }, "bad.yaml", "zz9",
     "rec"},
    {"scenario: disconnected route",
     [](const TempDir& d) { return RunScenario(d, Scenario("  route:", "  route: [e1, e3]")); }, "bad.yaml", "e3", "rec"},
    {"scenario: lane out of range", [](const TempDir& d) { return RunScenario(d, Scenario("  lane:", "  lane: 5")); },
     "bad.yaml", "lane", "rec"},
    {"scenario: depart_pos beyond the edge",
     [](const TempDir& d) { return RunScenario(d, Scenario("  depart_pos:", "  depart_pos: 5000")); }, "bad.yaml",
     "depart_pos", "rec"},
    {"scenario: routes file missing",
     [](const TempDir& d) { return RunScenario(d, Scenario() + "routes: [nowhere.rou.xml]\n"); }, "nowhere.rou.xml", "",
     "rec"},
    {"scenario: unknown controller",
     [](const TempDir& d) { return "run " + d.Write("bad.yaml", Scenario() + "controller: fuzzy\n").string(); }, "bad.yaml",
     "controller", "rec"},
    {"scenario: unknown criterion",
     [](const TempDir& d) { return RunScenario(d, Scenario() + "criteria: {lateral_rmse_mm: {max: 1}}\n"); },
     "bad.yaml", "lateral_rmse_mm", "rec"},
    // Training configs.
    {"config: unknown key", [](const TempDir& d) { return Train(d, TrainConfig("learning_rate: 3\n")); }, "bad.yaml",
     "learning_rate: unknown key", "out"},
    {"config: unknown plant", [](const TempDir& d) { return Train(d, TrainConfig("plant: rigid\n")); }, "bad.yaml",
     "plant: expected kinematic or dynamic, got 'rigid'", "out"},
    {"config: unknown reward weight", [](const TempDir& d) { return Train(d, TrainConfig("reward: {lateral: 1, fun: 2}\n")); },
     "bad.yaml", "reward.fun: unknown key", "out"},
    {"config: unknown algorithm", [](const TempDir& d) { return Train(d, TrainConfig("", "sarsa")); }, "bad.yaml",
     "algorithm", "out"},
    {"config: no scenarios", [](const TempDir& d) { return Train(d, "algorithm: ddpg\nsteps: 10\n"); }, "bad.yaml",
     "scenarios", "out"},
    {"config: zero steps",
     [](const TempDir& d) { return Train(d, "algorithm: ddpg\nscenarios: [" + (SourceDir() / "scenarios/default.yaml").string() + "]\nsteps: 0\n"); },
     "bad.yaml", "steps", "out"},
    {"config: reversed range",
     [](const TempDir& d) { return Train(d, TrainConfig("randomize: {speed: [20, 8]}\n")); }, "bad.yaml",
     "randomize.speed", "out"},
    {"config: batch above buffer",
     [](const TempDir& d) { return Train(d, TrainConfig("ddpg: {batch: 512, buffer: 100, learning_starts: 600}\n")); },
     "bad.yaml", "buffer", "out"},
    {"config: gamma out of range", [](const TempDir& d) { return Train(d, TrainConfig("ddpg: {gamma: 2}\n")); },
     "bad.yaml", "gamma", "out"},
    {"config: layer width not a number",
     [](const TempDir& d) { return Train(d, TrainConfig("ddpg: {hidden: [64, x]}\n")); }, "bad.yaml", "ddpg.hidden",
     "out"},
    {"config: scenario missing",
     [](const TempDir& d) { return Train(d, "algorithm: ddpg\nscenarios: [nowhere.yaml]\n"); }, "nowhere.yaml", "",
     "out"},
    // Checkpoints and policies.
    {"checkpoint: not a checkpoint", [](const TempDir& d) { return RunPolicy(d, "ddpg", "hello\n"); }, "bad.policy",
     "not a FrenetTrack checkpoint", "rec"},
    {"checkpoint: truncated",
     [](const TempDir& d) {
       const std::string b = ReadFile(Policy("ddpg_frenet.policy"));
       return RunPolicy(d, "ddpg", b.substr(0, b.size() / 2));
     },
     "bad.policy", "checksum", "rec"},
    {"checkpoint: flipped byte",
     [](const TempDir& d) {
       std::string b = ReadFile(Policy("ddpg_frenet.policy"));
       b[b.size() / 2] = static_cast<char>(b[b.size() / 2] ^ 0x40);
       return RunPolicy(d, "ddpg", b);
     },
     "bad.policy", "checksum", "rec"},
    {"checkpoint: wrong version",
     [](const TempDir& d) {
       std::string b = ReadFile(Policy("ddpg_frenet.policy"));
       const std::uint32_t v = 2;
       std::memcpy(&b[8], &v, sizeof v);
       const std::uint64_t sum = ft::Fnv1a(b.data(), b.size() - 8);  // a valid checksum on the wrong version
       std::memcpy(&b[b.size() - 8], &sum, sizeof sum);
       return RunPolicy(d, "ddpg", b);
     },
     "bad.policy", "version 2", "rec"},
    {"checkpoint: wrong architecture (Cartesian policy for the Frenet controller)",
     [](const TempDir& d) { return RunPolicy(d, "ddpg", ReadFile(Policy("ddpg_cartesian.policy"))); }, "bad.policy", "",
     "rec"},
    {"checkpoint: wrong algorithm (PPO policy for DDPG)",
     [](const TempDir& d) { return RunPolicy(d, "ddpg", ReadFile(Policy("ppo_frenet.policy"))); }, "bad.policy", "", "rec"},
    // With tuned gains too, a classic controller refuses a policy (that path once skipped the check).
    {"run: policy for a classic controller with --gains",
     [](const TempDir& d) {
       return "run --controller lqr --gains " + (SourceDir() / "policy/models/classic_gains.json").string() +
              " --policy " + Policy("ddpg_frenet.policy") + " --record " + (d.path() / "rec").string();
     },
     "--policy", "lqr is a classic controller; it takes no policy", "rec"},
    {"checkpoint: resume from a corrupt training checkpoint",
     [](const TempDir& d) {
       std::filesystem::create_directories(d.path() / "run");
       WriteBytes(d.path() / "run/checkpoint.ckpt", "FTCKPT\n");
       return "train " + d.Write("ok.yaml", TrainConfig("")).string() + " --out " + (d.path() / "run").string() + " --resume";
     },
     "checkpoint.ckpt", "", "run/log.csv"},
    // Recordings.
    {"recording: folder missing", [](const TempDir& d) { return "replay " + (d.path() / "nothing").string(); }, "nothing",
     "not a recording folder", ""},
    {"recording: trajectory.csv missing",
     [](const TempDir& d) { return Replay(d, [](const auto& r) { std::filesystem::remove(r / "trajectory.csv"); }); },
     "trajectory.csv", "missing", ""},
    {"recording: bad header",
     [](const TempDir& d) { return Replay(d, [](const auto& r) { ReplaceInFile(r / "trajectory.csv", "t,x,y", "t,y,x"); }); },
     "trajectory.csv", "header", ""},
    {"recording: non-numeric cell",
     [](const TempDir& d) {
       return Replay(d, [](const auto& r) { ReplaceInFile(r / "trajectory.csv", "action_accel\n", "action_accel\nzero"); });
     },
     "trajectory.csv", "line 2", ""},
    {"recording: scenario.json not JSON",
     [](const TempDir& d) { return Replay(d, [](const auto& r) { WriteBytes(r / "scenario.json", "{\"seed\": "); }); },
     "scenario.json", "", ""},
    // CSV input of `frenet`.
    {"frenet csv: non-numeric", [](const TempDir& d) { return Frenet(d, "x,y\n10,abc\n"); }, "in.csv", "line 2", "out.csv"},
    {"frenet csv: too many columns", [](const TempDir& d) { return Frenet(d, "1,2,3,4,5,6,7\n"); }, "in.csv", "columns",
     "out.csv"},
    {"frenet csv: NaN", [](const TempDir& d) { return Frenet(d, "s,l\n10,nan\n", true); }, "in.csv", "finite",
     "out.csv"},
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitsTwoWithOneLineNamingFileAndProblemAndWritesNothing) {
  const Case& c = GetParam();
  TempDir dir;
  const std::string args = c.setup(dir);
  const CommandResult r = RunFrenettrack(args);
  EXPECT_EQ(r.exit_code, 2) << c.name << "\n" << args << "\n" << r.err;
  EXPECT_EQ(LineCount(r.err), 1) << c.name << "\n" << r.err;
  EXPECT_NE(r.err.find(c.file), std::string::npos) << c.name << ": the message should name " << c.file << "\n" << r.err;
  EXPECT_NE(r.err.find(c.problem), std::string::npos) << c.name << ": the message should say " << c.problem << "\n" << r.err;
  if (!c.no_output.empty()) {
    EXPECT_FALSE(std::filesystem::exists(dir.path() / c.no_output)) << c.name << ": left " << c.no_output;
  }
}

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  std::string n;
  for (char ch : info.param.name) n += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, ::testing::ValuesIn(kCases), CaseName);

TEST(BadInputCatalogue, HasAtLeastThirtyCases) { EXPECT_GE(std::size(kCases), 30u); }

}  // namespace
}  // namespace ft::test
