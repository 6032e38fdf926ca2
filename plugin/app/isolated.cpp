#include "plugin/app/isolated.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <vector>
#include <stdexcept>

#include "policy/common/errors.h"

namespace ft {

std::string IsolatedOutcome::Describe() const {
  if (signal != 0) return "signal " + std::to_string(signal) + " (" + ::strsignal(signal) + ")";
  return "exit code " + std::to_string(exit_code);
}

namespace {

bool WriteAll(int fd, const std::string& s) {
  size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

// Our temporary files carry the pid of the process that made them ("frenettrack-KIND-PID-N..."): a child
// ends with _exit or a crash, so its destructors never remove the ones it made.
void RemoveTemporaryFilesOf(pid_t pid) {
  std::error_code ec;
  const std::string mark = "-" + std::to_string(pid) + "-";
  std::vector<std::filesystem::path> doomed;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::temp_directory_path(), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("frenettrack-", 0) == 0 && name.find(mark) != std::string::npos) doomed.push_back(entry.path());
  }
  for (const auto& p : doomed) std::filesystem::remove_all(p, ec);
}

}  // namespace

IsolatedOutcome RunIsolated(const std::function<std::string()>& work) {
  int fds[2];
  if (::pipe(fds) != 0) throw RuntimeFailure(std::string("pipe failed: ") + std::strerror(errno));
  std::fflush(nullptr);  // or buffered output would be written twice, once by each process
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw RuntimeFailure(std::string("fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    // The first byte says what follows: 'R' the result, 'I'/'F' an InputError/RuntimeFailure's message.
    std::string message;
    try {
      message = "R" + work();
    } catch (const InputError& e) {
      message = std::string("I") + e.what();
    } catch (const std::exception& e) {
      message = std::string("F") + e.what();
    } catch (...) {
      message = "Fan unknown exception";
    }
    std::fflush(nullptr);
    ::_exit(WriteAll(fds[1], message) ? 0 : 3);  // no destructors: the parent owns all the fork copied
  }
  ::close(fds[1]);
  IsolatedOutcome out;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    out.payload.append(buf, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw RuntimeFailure(std::string("waitpid failed: ") + std::strerror(errno));
  }
  RemoveTemporaryFilesOf(pid);
  if (WIFSIGNALED(status)) out.signal = WTERMSIG(status);
  if (WIFEXITED(status)) out.exit_code = WEXITSTATUS(status);
  if (!WIFEXITED(status) || out.exit_code != 0 || out.payload.empty()) {
    out.payload.clear();
    return out;
  }
  const char kind = out.payload[0];
  out.payload.erase(0, 1);
  if (kind == 'I') throw InputError(out.payload);
  if (kind == 'F') throw RuntimeFailure(out.payload);
  out.ok = true;
  return out;
}

}  // namespace ft
