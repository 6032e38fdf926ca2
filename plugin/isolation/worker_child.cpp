#include "plugin/isolation/worker_child.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "common/errors.h"
#include "common/temp_files.h"

namespace ft {
namespace {

bool WriteAll(int fd, const char* data, size_t size) {
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

bool ReadAll(int fd, char* data, size_t size) {
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::read(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

// A message: its length (8 bytes, this machine's order: both ends are this binary), then its bytes.
bool WriteMessage(int fd, const std::string& m) {
  const std::uint64_t size = m.size();
  return WriteAll(fd, reinterpret_cast<const char*>(&size), sizeof size) && WriteAll(fd, m.data(), m.size());
}

std::optional<std::string> ReadMessage(int fd) {
  std::uint64_t size = 0;
  if (!ReadAll(fd, reinterpret_cast<char*>(&size), sizeof size)) return std::nullopt;
  std::string m(size, '\0');
  if (!ReadAll(fd, m.data(), m.size())) return std::nullopt;
  return m;
}

[[noreturn]] void ServeInChild(const std::function<WorkerChild::Serve()>& make, int in, int out) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // a rank that dies takes its SUMO along
  // The rank decides when to stop (rank 0 says so); a signal to the job must not end the child first.
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, SIG_IGN);
  WorkerChild::Serve serve;
  for (;;) {
    const std::optional<std::string> request = ReadMessage(in);
    if (!request) ::_exit(0);  // the rank closed the pipe: done
    // The first byte says what follows: 'R' the reply, 'I'/'F' an InputError/RuntimeFailure's message.
    std::string reply;
    try {
      if (!serve) serve = make();
      reply = "R" + serve(*request);
    } catch (const InputError& e) {
      reply = std::string("I") + e.what();
    } catch (const std::exception& e) {
      reply = std::string("F") + e.what();
    }
    std::fflush(nullptr);
    if (!WriteMessage(out, reply) || reply[0] != 'R') ::_exit(3);  // no destructors: the rank owns what fork copied
  }
}

}  // namespace

void WorkerChild::Start() {
  tmp_.emplace("worker");
  int down[2], up[2];
  if (::pipe(down) != 0) throw RuntimeFailure(std::string("pipe failed: ") + std::strerror(errno));
  if (::pipe(up) != 0) {
    ::close(down[0]);
    ::close(down[1]);
    throw RuntimeFailure(std::string("pipe failed: ") + std::strerror(errno));
  }
  std::signal(SIGPIPE, SIG_IGN);  // a child that died is a failed write, not this process's end
  std::fflush(nullptr);           // or buffered output would be written twice
  const pid_t pid = ::fork();
  if (pid < 0) {
    for (const int fd : {down[0], down[1], up[0], up[1]}) ::close(fd);
    throw RuntimeFailure(std::string("fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(down[1]);
    ::close(up[0]);
    ::setenv("TMPDIR", tmp_->path().c_str(), 1);
    ServeInChild(make_, down[0], up[1]);
  }
  ::close(down[0]);
  ::close(up[1]);
  pid_ = pid;
  to_child_ = down[1];
  from_child_ = up[0];
  RegisterChild(pid_);
}

void WorkerChild::Stop() {
  if (pid_ < 0) return;
  ::close(to_child_);  // the child exits at the end of its request pipe
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  ::close(from_child_);
  UnregisterChild(pid_);
  ended_ = IsolatedOutcome{};
  if (WIFSIGNALED(status)) ended_.signal = WTERMSIG(status);
  if (WIFEXITED(status)) ended_.exit_code = WEXITSTATUS(status);
  pid_ = -1;
  to_child_ = from_child_ = -1;
  tmp_.reset();
}

std::optional<std::string> WorkerChild::Call(const std::string& request) {
  if (pid_ < 0) Start();
  std::optional<std::string> reply;
  if (WriteMessage(to_child_, request)) reply = ReadMessage(from_child_);
  if (!reply || reply->empty()) {
    Stop();  // it died: reaped, with how it ended
    return std::nullopt;
  }
  const char kind = (*reply)[0];
  reply->erase(0, 1);
  if (kind == 'R') return reply;
  Stop();
  if (kind == 'I') throw InputError(*reply);
  throw RuntimeFailure(*reply);
}

}  // namespace ft
