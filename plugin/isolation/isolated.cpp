#include "plugin/isolation/isolated.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <stdexcept>

#include "common/errors.h"
#include "common/temp_files.h"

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

}  // namespace

bool IsolatedOutcome::crashed() const {
  return signal == SIGABRT || signal == SIGSEGV || signal == SIGBUS || signal == SIGFPE;
}

IsolatedOutcome RunIsolated(const std::function<std::string()>& work, const std::function<void(pid_t)>& started) {
  // The child's own temporary folder (its TMPDIR): a child ends by _exit or a crash and never runs the
  // destructors that remove its temporary files, so the parent removes the folder.
  const TempDir tmp("run");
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
    ::setenv("TMPDIR", tmp.path().c_str(), 1);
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
  RegisterChild(pid);
  if (started) started(pid);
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
  UnregisterChild(pid);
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
