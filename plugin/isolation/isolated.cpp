#include "plugin/isolation/isolated.h"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <thread>
#include <tuple>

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

void IsolatedOutcome::Rethrow() const {
  if (thrown == 'I') throw InputError(payload);
  if (thrown == 'F') throw RuntimeFailure(payload);
}

namespace {

// Forks a child that runs `work` with `tmp` as its TMPDIR, writes what it made to the pipe and _exits.
// Returns the child's pid and the pipe's read end.
std::pair<pid_t, int> Fork(const std::function<std::string()>& work, const TempDir& tmp) {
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
  return {pid, fds[0]};
}

// Waits for the child whose pipe has ended and makes its outcome of what it wrote.
IsolatedOutcome Finish(pid_t pid, std::string data) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw RuntimeFailure(std::string("waitpid failed: ") + std::strerror(errno));
  }
  UnregisterChild(pid);
  IsolatedOutcome out;
  if (WIFSIGNALED(status)) out.signal = WTERMSIG(status);
  if (WIFEXITED(status)) out.exit_code = WEXITSTATUS(status);
  if (!WIFEXITED(status) || out.exit_code != 0 || data.empty()) return out;
  const char kind = data[0];
  out.payload = data.substr(1);
  if (kind == 'I' || kind == 'F') out.thrown = kind;
  else out.ok = true;
  return out;
}

}  // namespace

IsolatedOutcome RunIsolated(const std::function<std::string()>& work, const std::function<void(pid_t)>& started) {
  // The child's own temporary folder (its TMPDIR): a child ends by _exit or a crash and never runs the
  // destructors that remove its temporary files, so the parent removes the folder.
  const TempDir tmp("run");
  const auto [pid, fd] = Fork(work, tmp);
  if (started) started(pid);
  std::string data;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    data.append(buf, static_cast<size_t>(n));
  }
  ::close(fd);
  IsolatedOutcome out = Finish(pid, std::move(data));
  out.Rethrow();
  return out;
}

int MachineCores() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

struct IsolatedPool::Child {
  size_t index = 0;
  std::unique_ptr<TempDir> tmp;
  pid_t pid = -1;
  int fd = -1;
  std::string data;
};

IsolatedPool::IsolatedPool(int jobs, std::function<void(size_t, const IsolatedOutcome&)> ended)
    : jobs_(std::max(1, jobs)), ended_(std::move(ended)) {}

IsolatedPool::~IsolatedPool() {
  for (const auto& c : running_) {
    ::kill(c->pid, SIGTERM);
    ::close(c->fd);
    while (::waitpid(c->pid, nullptr, 0) < 0 && errno == EINTR) {
    }
    UnregisterChild(c->pid);
  }
}

size_t IsolatedPool::Submit(const std::function<std::string()>& work) {
  ThrowIfAnyThrew();
  while (static_cast<int>(running_.size()) >= jobs_) ReapOne();
  ThrowIfAnyThrew();
  auto c = std::make_unique<Child>();
  c->index = outcomes_.size();
  c->tmp = std::make_unique<TempDir>("run");
  std::tie(c->pid, c->fd) = Fork(work, *c->tmp);
  outcomes_.emplace_back();
  running_.push_back(std::move(c));
  return outcomes_.size() - 1;
}

std::vector<IsolatedOutcome> IsolatedPool::Wait() {
  while (!running_.empty()) ReapOne();
  ThrowIfAnyThrew();
  return outcomes_;
}

void IsolatedPool::ThrowIfAnyThrew() {
  const auto threw = [&] {
    return std::any_of(outcomes_.begin(), outcomes_.end(), [](const IsolatedOutcome& o) { return o.thrown != 0; });
  };
  if (!threw()) return;
  while (!running_.empty()) ReapOne();
  for (const IsolatedOutcome& o : outcomes_) o.Rethrow();
}

void IsolatedPool::ReapOne() {
  std::vector<pollfd> fds;
  for (const auto& c : running_) fds.push_back({c->fd, POLLIN, 0});
  for (;;) {
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw RuntimeFailure(std::string("poll failed: ") + std::strerror(errno));
    }
    bool any_ended = false;
    for (size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].revents == 0) continue;
      Child& c = *running_[i];
      char buf[65536];
      ssize_t n;
      do {
        n = ::read(c.fd, buf, sizeof buf);
      } while (n < 0 && errno == EINTR);
      if (n > 0) {
        c.data.append(buf, static_cast<size_t>(n));
        continue;
      }
      ::close(c.fd);
      c.fd = -1;
      outcomes_[c.index] = Finish(c.pid, std::move(c.data));
      if (ended_) ended_(c.index, outcomes_[c.index]);
      any_ended = true;
    }
    if (any_ended) break;
  }
  running_.erase(std::remove_if(running_.begin(), running_.end(), [](const auto& c) { return c->fd < 0; }), running_.end());
}

}  // namespace ft
