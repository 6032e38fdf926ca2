// SUMO failing under a run, through the CLI as a user meets it: the sumo server killed mid-episode
// (libtraci), a net SUMO rejects (both backends), a warnings flood. Each must exit 3 with one clear line,
// keep the recording up to the failure (when there was one), and leave no sumo process behind.
#include <gtest/gtest.h>

#include <csignal>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/common/test_util.h"

namespace ft::test {
namespace {

// The last line of stderr that is ours (SUMO's own warnings and errors come before it).
std::string OurLine(const std::string& err) {
  std::string last, line;
  std::istringstream in(err);
  while (std::getline(in, line)) {
    if (line.rfind("frenettrack", 0) == 0) last = line;
  }
  return last;
}

int OurLines(const std::string& err) {
  int n = 0;
  std::string line;
  std::istringstream in(err);
  while (std::getline(in, line)) n += line.rfind("frenettrack", 0) == 0;
  return n;
}

void ExpectNoSumoLeft(const TempDir& dir) {
  // Every sumo of these runs names a file in the test's folder on its command line.
  for (int i = 0; i < 50 && !ProcessesMentioning(dir.path().string()).empty(); ++i) usleep(20000);
  for (const ProcessInfo& p : ProcessesMentioning(dir.path().string())) {
    ADD_FAILURE() << "left behind: pid " << p.pid << " (" << p.name << ", state " << p.state << "): " << p.cmdline;
  }
}

// 1,500 vehicle types that each make SUMO warn (tau below the step length): a real flood from SUMO.
std::string FloodRoutes() {
  std::string routes = "<routes>\n";
  for (int i = 0; i < 1500; ++i) routes += "  <vType id=\"t" + std::to_string(i) + "\" tau=\"0.05\"/>\n";
  return routes + "</routes>\n";
}

// The sumo server a run spawned, once its exec is complete (its command line names the port); pid 0
// if none appeared within 5 s.
ProcessInfo WaitForSumoChild(int run_pid) {
  for (int i = 0; i < 500; ++i) {
    for (const ProcessInfo& p : Processes()) {
      if (p.ppid == run_pid && p.name == "sumo" && p.cmdline.find("--remote-port") != std::string::npos) return p;
    }
    usleep(10000);
  }
  return ProcessInfo{};
}

// The ring road for 30 laps: long enough to kill its server while it runs.
std::filesystem::path LongRing(const TempDir& dir) {
  std::string route;
  for (int lap = 0; lap < 30; ++lap) route += std::string(lap ? ", " : "") + "e1, e2, e3, e4";
  return dir.Write("ring_long.yaml", "net: " + (SourceDir() / "networks/ring/ring.net.xml").string() + "\nroutes: [" +
                                         (SourceDir() / "scenarios/ring.rou.xml").string() + "]\nego: {route: [" + route +
                                         "], lane: 1, depart_pos: 60.0, speed: 18.0}\nduration: 80000\nseed: 11\n");
}

TEST(SumoFailure, ServerKilledMidEpisodeExitsThreeAndKeepsTheRecording) {
  TempDir dir;
  const auto rec = dir.path() / "rec";
  const int pid = SpawnFrenettrack({"run", LongRing(dir).string(), "--controller", "mpc", "--backend", "traci",
                                    "--record", rec.string()},
                                   dir.path() / "out.txt", dir.path() / "err.txt");
  // Wait for its sumo (a child of that run), let it drive a while, then kill the server.
  const int sumo = WaitForSumoChild(pid).pid;
  ASSERT_GT(sumo, 0) << "no sumo child seen";
  usleep(1500000);
  kill(sumo, SIGKILL);
  EXPECT_EQ(WaitExit(pid), 3);
  const std::string err = ReadFile(dir.path() / "err.txt");
  EXPECT_EQ(OurLines(err), 1) << err;
  const std::string line = OurLine(err);
  EXPECT_NE(line.find("sumo was killed by signal 9"), std::string::npos) << line;
  EXPECT_NE(line.find("recording up to the failure in " + rec.string()), std::string::npos) << line;
  // The recording holds the steps driven until then, says it is incomplete and why.
  std::ifstream csv(rec / "trajectory.csv");
  int rows = 0;
  for (std::string l; std::getline(csv, l);) ++rows;
  EXPECT_GT(rows, 100);
  const nlohmann::json header = nlohmann::json::parse(ReadFile(rec / "scenario.json"));
  EXPECT_EQ(header.value("complete", true), false);
  EXPECT_NE(header.value("failure", std::string()).find("killed by signal 9"), std::string::npos);
  const nlohmann::json metrics = nlohmann::json::parse(ReadFile(rec / "metrics.json"));
  EXPECT_EQ(metrics.at("steps").get<long>(), rows - 1);
  EXPECT_TRUE(std::filesystem::exists(rec / "fcd.xml"));
  EXPECT_TRUE(std::filesystem::exists(rec / "sumo.log"));
  ExpectNoSumoLeft(dir);
}

TEST(SumoFailure, NetThatSumoRejectsExitsThreeWithSumosReason) {
  TempDir dir;
  // A junction removed: our own reading of the net does not need it, SUMO's does.
  std::string net = ReadFile(SourceDir() / "networks/s_curve/s_curve.net.xml");
  net = std::regex_replace(net, std::regex("<junction id=\"n2\"[^]*?</junction>\\n"), "");
  dir.Write("broken.net.xml", net);
  const auto scenario = dir.Write("broken.yaml", "net: broken.net.xml\nroutes: [" +
                                                     (SourceDir() / "scenarios/s_curve.rou.xml").string() +
                                                     "]\nego: {route: [e1, e2, e3, e4], depart_pos: 40.0}\n");
  for (const char* backend : {"libsumo", "traci"}) {
    const auto rec = dir.path() / (std::string("rec_") + backend);
    const CommandResult r = RunFrenettrack("run " + scenario.string() + " --controller mpc --backend " + backend +
                                           " --record " + rec.string());
    EXPECT_EQ(r.exit_code, 3) << backend << r.err;
    EXPECT_EQ(OurLines(r.err), 1) << r.err;
    EXPECT_NE(OurLine(r.err).find("SUMO says: Unknown from-node 'n2'"), std::string::npos) << backend << r.err;
    EXPECT_FALSE(std::filesystem::exists(rec)) << backend << ": a run that never started leaves no recording";
  }
  ExpectNoSumoLeft(dir);
}

TEST(SumoFailure, WarningsFloodStopsTheRunWithExitThree) {
  TempDir dir;
  dir.Write("flood.rou.xml", FloodRoutes());
  const auto scenario = dir.Write("flood.yaml", "net: " + (SourceDir() / "networks/s_curve/s_curve.net.xml").string() +
                                                    "\nroutes: [flood.rou.xml]\nego: {route: [e1, e2, e3, e4], "
                                                    "depart_pos: 40.0}\n");
  const auto rec = dir.path() / "rec";
  const CommandResult r = RunFrenettrack("run " + scenario.string() + " --controller mpc --record " + rec.string());
  EXPECT_EQ(r.exit_code, 3) << r.err.substr(r.err.size() > 2000 ? r.err.size() - 2000 : 0);
  EXPECT_EQ(OurLines(r.err), 1);
  EXPECT_NE(OurLine(r.err).find("printed more than 1000 warnings"), std::string::npos) << OurLine(r.err);
  EXPECT_NE(OurLine(r.err).find((rec / "sumo.log").string()), std::string::npos) << OurLine(r.err);
  int warnings = 0;
  std::ifstream log(rec / "sumo.log");
  for (std::string l; std::getline(log, l);) warnings += l.rfind("Warning:", 0) == 0;
  EXPECT_GE(warnings, 1500);
  EXPECT_TRUE(std::filesystem::exists(rec / "trajectory.csv"));
  // The same scenario with the limit lifted runs to its end.
  const auto lifted = dir.Write("lifted.yaml", ReadFile(scenario) + "max_sumo_warnings: 0\n");
  EXPECT_EQ(RunFrenettrack("run " + lifted.string() + " --controller mpc").exit_code, 0);
  ExpectNoSumoLeft(dir);
}

// SUMO 1.15 can take a run's process down (it asserted in MSVehicle::getBackPositionOnLane on joined, seed 5,
// until the ego's line kept off bus lanes; it segfaulted on a route through a junction twice until those
// junction lanes counted as a self-crossing). `eval` runs each run in a child, so such a crash costs that run,
// counted as a failure by its cause, and the other runs are measured as before. With no such crash left to
// provoke, the first run's process is sent SIGABRT from outside while it drives, as SUMO's assert does.
TEST(SumoFailure, ACrashedRunCostsEvalOneRunNotTheWholeEvaluation) {
  const std::string joined = (SourceDir() / "scenarios/corpus/joined.yaml").string();
  TempDir dir;
  const auto json = dir.path() / "runs.json";
  const auto tmp = dir.path() / "tmp";  // the runs' temporary files, which a killed child cannot remove
  std::filesystem::create_directories(tmp);
  const std::string eval = "TMPDIR=" + tmp.string() + " " + FrenetTrackBinary() + " eval --scenarios " + joined +
                           " --controllers mpc --seeds 4 --speed 5 --json " + json.string() + " --csv " +
                           (dir.path() / "table.csv").string();
  // The first child of eval seen (seed 1's run), once it has driven for a while, gets the signal.
  const std::string children = "for p in /proc/[0-9]*; do grep -qs \"^PPid:[[:space:]]*$pid\\$\" $p/status && "
                               "echo ${p#/proc/}; done";
  const CommandResult r = RunCommand("sh -c '" + eval + " & pid=$!; child=; for i in $(seq 600); do child=$(" +
                                     children + " | head -n 1); [ -n \"$child\" ] && break; sleep 0.05; done; "
                                     "sleep 0.3; kill -ABRT $child; wait $pid'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("[1/4 failed: 1 SUMO abort]"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("seed 1, ended in a crash (signal 6"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(tmp)) << (*std::filesystem::directory_iterator(tmp)).path();
  const std::string csv = ReadFile(dir.path() / "table.csv");
  const std::string header = csv.substr(0, csv.find('\n')), row = csv.substr(csv.find('\n') + 1);
  EXPECT_NE(header.find(",failed_time_limit,failed_sumo_abort,failed_stuck,failed_other"), std::string::npos) << header;
  EXPECT_NE(row.find(",0,0,0,0,1,0,0"), std::string::npos) << row;  // one SUMO abort, nothing else
  std::ifstream in(json);
  const nlohmann::json runs = nlohmann::json::parse(in);
  ASSERT_EQ(runs.size(), 4u);
  for (const nlohmann::json& run : runs) {
    if (run["seed"] == 1) {
      EXPECT_EQ(run["failure"], "SUMO abort");
      EXPECT_EQ(run["controller"], "mpc");
    } else {
      EXPECT_TRUE(run["failure"].is_null()) << run.dump();
      EXPECT_GT(run["steps"].get<long>(), 100);  // a real drive, measured as before
    }
  }
}

// Starts `frenettrack COMMAND` with TMPDIR `tmp`, sends it `sig` once its SUMO log is there (the run is
// under way), and expects it to end of that signal with nothing left in `tmp`. A shell's background job
// starts with SIGINT ignored, which frenettrack keeps (as for nohup's SIGHUP): env gives it SIGINT back.
void ExpectSignalLeavesNoTemporaryFiles(const std::string& command, int sig, const std::filesystem::path& tmp) {
  std::filesystem::create_directories(tmp);
  const CommandResult r = RunCommand(
      "sh -c 'TMPDIR=" + tmp.string() + " env --default-signal=INT " + FrenetTrackBinary() + " " + command + " > /dev/null 2>&1 & pid=$!; " +
      "for i in $(seq 400); do [ -n \"$(find " + tmp.string() + " -name \"frenettrack-sumo-*\")\" ] && break; " +
      "sleep 0.05; done; sleep 0.3; kill -" + std::to_string(sig) + " $pid; wait $pid; echo exit $?'");
  const std::string at = command.substr(0, command.find(' ')) + " on signal " + std::to_string(sig);
  EXPECT_NE(r.out.find("exit " + std::to_string(128 + sig)), std::string::npos) << at << ": " << r.out << r.err;
  std::vector<std::string> left;
  for (const auto& e : std::filesystem::recursive_directory_iterator(tmp)) left.push_back(e.path().string());
  EXPECT_TRUE(left.empty()) << at << ": " << (left.empty() ? "" : left.front());
}

// Interrupted (Ctrl-C, or a batch system's SIGTERM), `run` and `eval` exit as the signal says and leave no
// temporary file behind: SUMO's copy of the thinned net, SUMO's log, eval's per-run folders. Before, every
// interrupted run left its copy of the net in /tmp (pasubio's is 390 kB).
TEST(SumoFailure, InterruptedRunsLeaveNoTemporaryFiles) {
  const std::string pasubio = (SourceDir() / "scenarios/corpus/pasubio.yaml").string();
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    for (const std::string& command : {"run " + pasubio + " --controller mpc --speed 3",
                                       "eval --scenarios " + pasubio + " --controllers mpc --seeds 3 --speed 3"}) {
      TempDir dir;
      ExpectSignalLeavesNoTemporaryFiles(command, sig, dir.path() / "tmp");
    }
  }
}

// A crash (SIGABRT is what SUMO's assertions raise, SIGSEGV a fault) in a command that runs libsumo in its
// own process, here `train` and `bench cosim`: it still dies of the signal, but its temporary files go
// first (before, each such crash left SUMO's copy of the net in /tmp; on an OSM import 5 MB).
TEST(SumoFailure, ACrashLeavesNoTemporaryFiles) {
  const std::string pasubio = (SourceDir() / "scenarios/corpus/pasubio.yaml").string();
  for (const int sig : {SIGABRT, SIGSEGV}) {
    TempDir dir;
    const auto cfg = dir.Write("train.yaml", "algorithm: ddpg\nscenarios: [" + pasubio + "]\nsteps: 100000\n"
                                             "ddpg: {hidden: [8], batch: 8, buffer: 64, learning_starts: 8}\n");
    ExpectSignalLeavesNoTemporaryFiles("train " + cfg.string() + " --out " + (dir.path() / "out").string(), sig,
                                       dir.path() / "train_tmp");
    ExpectSignalLeavesNoTemporaryFiles("bench cosim " + pasubio + " --controllers mpc", sig, dir.path() / "bench_tmp");
  }
}

// Training over a scenario that floods: SUMO's failure comes mid-training, after a checkpoint.
TEST(SumoFailure, TrainingSavesItsCheckpointAndLogBeforeReportingAFailure) {
  TempDir dir;
  dir.Write("flood.rou.xml", FloodRoutes());
  const std::string net = (SourceDir() / "networks/s_curve/s_curve.net.xml").string();
  dir.Write("good.yaml", "net: " + net + "\nego: {route: [e1, e2, e3, e4], depart_pos: 40.0}\n");
  dir.Write("flood.yaml", "net: " + net + "\nroutes: [flood.rou.xml]\nego: {route: [e1, e2, e3, e4], depart_pos: 40.0}\n");
  // Episodes are drawn from both; the first flooded one fails.
  const auto cfg = dir.Write("train.yaml", "algorithm: ddpg\nscenarios: [good.yaml, flood.yaml]\nsteps: 100000\nseed: 2\n"
                                           "checkpoint_every: 100\neval_every: 100000\n"
                                           "ddpg: {hidden: [8], batch: 8, buffer: 64, learning_starts: 8}\n");
  const auto out = dir.path() / "out";
  const CommandResult r = RunFrenettrack("train " + cfg.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.err.substr(r.err.size() > 2000 ? r.err.size() - 2000 : 0);
  const std::string line = OurLine(r.err);
  EXPECT_NE(line.find("printed more than 1000 warnings"), std::string::npos) << line;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(line, m, std::regex("checkpoint and log saved at step ([0-9]+)"))) << line;
  const long long saved = std::stoll(m[1]);
  EXPECT_GT(saved, 0);
  // What was saved is the training up to the failure: it resumes from exactly there.
  const auto good_only = dir.Write("resume.yaml", "algorithm: ddpg\nscenarios: [good.yaml]\nsteps: " + std::to_string(saved + 50) +
                                                      "\nseed: 2\ncheckpoint_every: 100\neval_every: 100000\n"
                                                      "ddpg: {hidden: [8], batch: 8, buffer: 64, learning_starts: 8}\n");
  const CommandResult again = RunFrenettrack("train " + good_only.string() + " --out " + out.string() + " --resume");
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("at step " + std::to_string(saved)), std::string::npos) << again.err;
  ExpectNoSumoLeft(dir);
}

// Sockets a process holds open (its fd table).
int Sockets(int pid) {
  int n = 0;
  std::error_code ec;
  for (const auto& fd : std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec)) {
    std::error_code lec;
    n += std::filesystem::read_symlink(fd.path(), lec).string().rfind("socket:", 0) == 0;
  }
  return n;
}

std::string Ss(const std::string& args) { return RunCommand("ss -H " + args).out; }

TEST(NetworkExposure, LibsumoRunOpensNoSocket) {
  TempDir dir;
  const int pid = SpawnFrenettrack({"run", LongRing(dir).string(), "--controller", "mpc"}, dir.path() / "out.txt",
                                   dir.path() / "err.txt");
  usleep(1500000);
  EXPECT_EQ(Sockets(pid), 0);
  EXPECT_EQ(Ss("-ltnup").find("pid=" + std::to_string(pid) + ","), std::string::npos) << Ss("-ltnup");
  kill(pid, SIGKILL);
  WaitExit(pid);
}

TEST(NetworkExposure, TraciServerAdmitsOnlyUsAndNoPortStaysOpen) {
  TempDir dir;
  const int pid = SpawnFrenettrack({"run", LongRing(dir).string(), "--controller", "mpc", "--backend", "traci"},
                                   dir.path() / "out.txt", dir.path() / "err.txt");
  const ProcessInfo server = WaitForSumoChild(pid);
  const int sumo = server.pid;
  ASSERT_GT(sumo, 0);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(server.cmdline, m, std::regex("--remote-port ([0-9]+)"))) << server.cmdline;
  const std::string port = m[1];
  usleep(1000000);
  // Connected over loopback; SUMO (which listens on every interface until then) stopped listening once
  // its one client, us, was in.
  const std::string established = Ss("-tnp state established '( sport = :" + port + " )'");
  EXPECT_NE(established.find("127.0.0.1:" + port), std::string::npos) << established;
  EXPECT_NE(established.find("pid=" + std::to_string(sumo) + ","), std::string::npos) << established;
  EXPECT_EQ(Ss("-ltn '( sport = :" + port + " )'"), "");
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(std::stoi(port)));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  EXPECT_NE(connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0) << "a second client got in";
  close(fd);
  kill(pid, SIGKILL);
  WaitExit(pid);
  ExpectNoSumoLeft(dir);
  // A whole traci run from start to end leaves no listening socket of its sumo behind either.
  const std::string scenario = dir.Write("short.yaml", "net: " + (SourceDir() / "networks/s_curve/s_curve.net.xml").string() +
                                                           "\nego: {route: [e1, e2, e3, e4], depart_pos: 40.0}\n").string();
  EXPECT_EQ(RunFrenettrack("run " + scenario + " --controller mpc --backend traci").exit_code, 0);
  EXPECT_EQ(Ss("-ltn '( sport = :" + port + " )'"), "");
  ExpectNoSumoLeft(dir);
}

}  // namespace
}  // namespace ft::test
