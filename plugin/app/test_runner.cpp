#include "plugin/app/test_runner.h"

#include <CLI/CLI.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "common/format.h"
#include "common/temp_files.h"
#include "plugin/app/commands.h"
#include "plugin/scenario/scenario.h"

namespace ft {
namespace {

struct Case {
  std::filesystem::path file;
  Scenario scenario;
  std::filesystem::path json, log;
  pid_t pid = -1;
  int exit_code = -1;
  double seconds = 0.0;
  std::chrono::steady_clock::time_point start;
  nlohmann::json metrics;
  std::string error;  // a failed run: its last message
  struct Result {
    Criterion criterion;
    double value = NAN;
    bool pass = false;
  };
  std::vector<Result> results;
};

std::vector<std::filesystem::path> Collect(const std::vector<std::string>& paths) {
  std::vector<std::filesystem::path> files;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec)) {
      std::vector<std::filesystem::path> found;
      for (const auto& e : std::filesystem::recursive_directory_iterator(p)) {
        if (e.is_regular_file() && e.path().extension() == ".yaml") found.push_back(e.path());
      }
      if (found.empty()) throw InputError(p + ": no scenario files (*.yaml) in this folder");
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (std::filesystem::is_regular_file(p, ec)) {
      files.emplace_back(p);
    } else {
      throw InputError(p + ": no such scenario file or folder");
    }
  }
  return files;
}

std::string LastLine(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty() && line.rfind("Warning", 0) != 0) last = line;
  }
  return last;
}

std::string XmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string Value(const Criterion& c, double v) {
  if (c.boolean) return v != 0.0 ? "true" : "false";
  if (std::isinf(v)) return "none";
  return Num(v);
}

void Start(Case& c, const std::string& exe, bool shield) {
  c.start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw RuntimeFailure("test: fork failed");
  if (pid == 0) {
    std::FILE* log = std::fopen(c.log.c_str(), "w");
    if (log != nullptr) {
      ::dup2(::fileno(log), STDOUT_FILENO);
      ::dup2(::fileno(log), STDERR_FILENO);
    }
    const std::string file = c.file.string(), json = c.json.string();
    std::vector<const char*> argv{exe.c_str(), "run", file.c_str(), "--json", json.c_str()};
    if (shield) argv.push_back("--shield");
    argv.push_back(nullptr);
    ::execv(exe.c_str(), const_cast<char* const*>(argv.data()));
    std::fprintf(stderr, "could not run %s\n", exe.c_str());
    ::_exit(127);
  }
  c.pid = pid;
}

// Runs every case, up to `jobs` at once, collecting them as they end.
void RunAll(std::vector<Case>& cases, int jobs, const std::string& exe, bool shield) {
  size_t next = 0, running = 0, done = 0;
  std::map<pid_t, size_t> by_pid;
  while (done < cases.size()) {
    while (running < static_cast<size_t>(jobs) && next < cases.size()) {
      Start(cases[next], exe, shield);
      by_pid[cases[next].pid] = next;
      ++next;
      ++running;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) break;
    const auto it = by_pid.find(pid);
    if (it == by_pid.end()) continue;
    Case& c = cases[it->second];
    c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - c.start).count();
    --running;
    ++done;
  }

}

struct Tally {
  long passed = 0, failed = 0, errors = 0;
};

// Reads each case's metrics, checks its criteria and prints the outcome.
Tally Judge(std::vector<Case>& cases) {
  Tally t;
  long& passed = t.passed;
  long& failed = t.failed;
  long& errors = t.errors;
  for (Case& c : cases) {
    if (c.exit_code == 0) {
      try {
        std::ifstream in(c.json);
        c.metrics = nlohmann::json::parse(in);
      } catch (const std::exception& e) {
        c.error = std::string("unreadable metrics: ") + e.what();
      }
    } else {
      c.error = LastLine(c.log);
      if (c.error.empty()) c.error = "frenettrack run exited with " + std::to_string(c.exit_code);
    }
    std::string controller = c.metrics.contains("controller") ? c.metrics["controller"].get<std::string>() : "";
    if (c.metrics.contains("plant")) controller += ", " + c.metrics["plant"].get<std::string>() + " plant";
    std::printf("%s%s\n", c.file.c_str(), controller.empty() ? "" : (" (" + controller + ")").c_str());
    if (!c.error.empty()) {
      ++errors;
      std::printf("  ERROR %s\n", c.error.c_str());
      continue;
    }
    for (const Criterion& cr : c.scenario.criteria) {
      Case::Result r;
      r.criterion = cr;
      const nlohmann::json& v = c.metrics[cr.metric];
      r.value = v.is_null() ? INFINITY : v.is_boolean() ? (v.get<bool>() ? 1.0 : 0.0) : v.get<double>();
      r.pass = cr.Holds(r.value);
      (r.pass ? passed : failed)++;
      std::printf("  %s %s = %s (%s)\n", r.pass ? "PASS" : "FAIL", cr.metric.c_str(), Value(cr, r.value).c_str(),
                  cr.Describe().c_str());
      c.results.push_back(r);
    }
  }
  return t;
}

std::string JUnitXml(const std::vector<Case>& cases, const Tally& t) {
  const long passed = t.passed, failed = t.failed, errors = t.errors;
  std::ostringstream x;
  double total = 0.0;
  for (const Case& c : cases) total += c.seconds;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << "<testsuites name=\"frenettrack\" tests=\"" << passed + failed + errors << "\" failures=\"" << failed
    << "\" errors=\"" << errors << "\" time=\"" << total << "\">\n";
  for (const Case& c : cases) {
    long f = 0;
    for (const auto& r : c.results) f += r.pass ? 0 : 1;
    const long n = c.error.empty() ? static_cast<long>(c.results.size()) : 1;
    x << "  <testsuite name=\"" << XmlEscape(c.file.string()) << "\" tests=\"" << n << "\" failures=\"" << f
      << "\" errors=\"" << (c.error.empty() ? 0 : 1) << "\" time=\"" << c.seconds << "\">\n";
    if (!c.error.empty()) {
      x << "    <testcase classname=\"" << XmlEscape(c.file.stem().string()) << "\" name=\"run\" time=\""
        << c.seconds << "\">\n      <error message=\"" << XmlEscape(c.error) << "\"/>\n    </testcase>\n";
    }
    for (const auto& r : c.results) {
      const std::string name = r.criterion.metric + " " + r.criterion.Describe();
      x << "    <testcase classname=\"" << XmlEscape(c.file.stem().string()) << "\" name=\"" << XmlEscape(name)
        << "\" time=\"" << c.seconds / static_cast<double>(c.results.size()) << "\">";
      if (!r.pass) {
        x << "\n      <failure message=\"" << XmlEscape(r.criterion.metric + " = " + Value(r.criterion, r.value) +
                                                         ", expected " + r.criterion.Describe())
          << "\"/>\n    ";
      }
      x << "</testcase>\n";
    }
    x << "  </testsuite>\n";
  }
  x << "</testsuites>\n";
  return x.str();
}

}  // namespace

int RunScenarioTests(const TestOptions& o) {
  if (o.jobs < 1) throw InputError("--jobs: expected at least 1, got " + std::to_string(o.jobs));
  std::vector<Case> cases;
  for (const auto& file : Collect(o.paths)) {
    Case c;
    c.file = file;
    c.scenario = Scenario::Load(file);
    if (c.scenario.criteria.empty()) {
      throw InputError(file.string() + ": criteria: required for `frenettrack test` (without them it tests nothing)");
    }
    cases.push_back(std::move(c));
  }
  const TempDir tmp_dir("test");
  const std::filesystem::path& tmp = tmp_dir.path();
  for (size_t i = 0; i < cases.size(); ++i) {
    cases[i].json = tmp / (std::to_string(i) + ".json");
    cases[i].log = tmp / (std::to_string(i) + ".log");
  }
  std::error_code ec;
  const std::string exe = std::filesystem::read_symlink("/proc/self/exe", ec).string();
  RunAll(cases, o.jobs, exe, o.shield);
  const Tally t = Judge(cases);
  std::printf("%zu scenarios, %ld criteria checked%s\n", cases.size(), t.passed + t.failed,
              t.errors > 0 ? (", " + std::to_string(t.errors) + " runs failed").c_str() : "");
  std::printf("%ld passed, %ld failed\n", t.passed, t.failed + t.errors);
  if (!o.junit.empty()) WriteFileAtomic(o.junit, JUnitXml(cases, t));
  if (t.errors > 0) return 3;
  return t.failed > 0 ? 1 : 0;
}

void AddTestCommand(CLI::App& app, CommandAction& action) {
  auto test_options = std::make_shared<TestOptions>();
  CLI::App* cmd = app.add_subcommand("test", "Run scenario files with pass/fail criteria");
  cmd->add_option("paths", test_options->paths, "Scenario files or folders")->required();
  cmd->add_option("--junit", test_options->junit, "Write JUnit XML to this file");
  cmd->add_option("--jobs", test_options->jobs, "Scenarios run in parallel")->check(CLI::Range(1, 256));
  cmd->add_flag("--shield", test_options->shield, "Every scenario runs with the safety shield on (see run --shield)");
  cmd->callback([test_options, &action] { action = [test_options] { return RunScenarioTests(*test_options); }; });
}

}  // namespace ft
