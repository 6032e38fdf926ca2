#include "plugin/sumo/sumo_process.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "common/errors.h"
#include "common/temp_files.h"
#include "plugin/sumo/sumo_build.h"

namespace ft {
namespace {

// True when /proc/net/tcp lists a socket listening on `port` (state 0A). Checking this way does not
// take SUMO's single client slot the way a probe connection would.
bool Listening(int port) {
  for (const char* table : {"/proc/net/tcp", "/proc/net/tcp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string slot, local, remote, state;
      fields >> slot >> local >> remote >> state;
      const auto colon = local.rfind(':');
      if (colon == std::string::npos || state != "0A") continue;
      if (std::stoi(local.substr(colon + 1), nullptr, 16) == port) return true;
    }
  }
  return false;
}

}  // namespace

int FreeLoopbackPort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw RuntimeFailure(std::string("socket: ") + std::strerror(errno));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t len = sizeof addr;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    const std::string err = std::strerror(errno);
    ::close(fd);
    throw RuntimeFailure("could not find a free loopback port: " + err);
  }
  ::close(fd);
  return ntohs(addr.sin_port);
}

namespace {

// Forks and execs argv_s[0] (searched on PATH) with no standard input and both outputs to `log_fd`, which
// the parent's side closes. Returns the child's pid, or -1 when fork failed.
pid_t SpawnWithLog(std::vector<std::string> argv_s, int log_fd) {
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null_fd = ::open("/dev/null", O_RDONLY);
    if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    ::execvp(argv[0], argv.data());
    std::fprintf(stderr, "could not run %s: %s\n", argv[0], std::strerror(errno));
    ::_exit(127);
  }
  ::close(log_fd);
  return pid;
}

}  // namespace

std::string SumoBinary(const std::string& name) { return std::string(sumo_build::kBinDir) + "/" + name; }
std::string SumoHome() { return sumo_build::kHome; }

std::string SumoLoadError(const std::vector<std::string>& args) {
  const std::filesystem::path log_path = NewTempPath("sumo-check", ".log");
  const int log_fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (log_fd < 0) return "";
  RegisterTempFile(log_path);
  std::vector<std::string> argv_s{SumoBinary("sumo")};
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool output = a.size() > 7 && (a.compare(a.size() - 7, 7, "-output") == 0 || a == "--error-log");
    if (output && i + 1 < args.size()) {
      ++i;  // this check must not touch the run's output files
      continue;
    }
    argv_s.push_back(a);
  }
  argv_s.insert(argv_s.end(), {"--end", "0"});
  const pid_t pid = SpawnWithLog(argv_s, log_fd);
  std::string error;
  if (pid > 0) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    std::ifstream in(log_path);
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("Error: ", 0) == 0) {
        error = line.substr(7);
        break;
      }
    }
  }
  RemoveTempFile(log_path);
  return error;
}

int SumoProcess::Start(const std::string& binary, const std::vector<std::string>& args) {
  Stop();
  binary_ = binary;
  const int port = FreeLoopbackPort();
  log_path_ = NewTempPath("sumo", ".log");
  const int log_fd = ::open(log_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (log_fd < 0) {
    throw RuntimeFailure("could not create a log file for sumo, " + log_path_ + ": " + std::strerror(errno));
  }
  RegisterTempFile(log_path_);

  std::vector<std::string> argv_s{binary};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  argv_s.insert(argv_s.end(), {"--remote-port", std::to_string(port), "--num-clients", "1"});
  const pid_t pid = SpawnWithLog(argv_s, log_fd);
  if (pid < 0) throw RuntimeFailure(std::string("fork for sumo failed: ") + std::strerror(errno));
  pid_ = pid;
  reaped_ = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!Listening(port)) {
    if (!Alive()) {
      const std::string note = ExitNote();
      Stop();
      throw RuntimeFailure(binary + " did not start: " + note);
    }
    if (std::chrono::steady_clock::now() > deadline) {
      Stop();
      throw RuntimeFailure(binary + " did not listen on port " + std::to_string(port) + " within 60 s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return port;
}

bool SumoProcess::Alive() {
  if (pid_ <= 0) return true;
  if (reaped_) return false;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == pid_) {
    reaped_ = true;
    status_ = status;
    return false;
  }
  return true;
}

std::string SumoProcess::LastLogLine() const {
  std::ifstream in(log_path_);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

void SumoProcess::WaitForExit(std::chrono::milliseconds limit) {
  if (pid_ <= 0) return;
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (Alive() && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

std::string SumoProcess::ExitNote() {
  if (pid_ <= 0 || Alive()) return "";
  std::string note;
  if (WIFEXITED(status_)) {
    note = binary_ + " exited with status " + std::to_string(WEXITSTATUS(status_));
  } else if (WIFSIGNALED(status_)) {
    note = binary_ + " was killed by signal " + std::to_string(WTERMSIG(status_));
  }
  const std::string last = LastLogLine();
  if (!last.empty()) note += ": " + last;
  return note;
}

void SumoProcess::ForwardLog() {
  if (log_path_.empty()) return;
  std::ifstream in(log_path_);
  std::string line;
  while (std::getline(in, line)) {
    // SUMO's own start-up chatter is noise here; its warnings and errors are not.
    if (line.rfind("Warning", 0) == 0 || line.rfind("Error", 0) == 0) std::cerr << line << "\n";
  }
  RemoveTempFile(log_path_);
  log_path_.clear();
}

void SumoProcess::Stop() {
  if (pid_ <= 0) return;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (Alive() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (Alive()) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    status_ = status;
    reaped_ = true;
  }
  ForwardLog();
  pid_ = -1;
}

}  // namespace ft
