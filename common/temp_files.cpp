#include "common/temp_files.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <string>

#include "common/errors.h"

namespace ft {
namespace {

constexpr int kSlots = 256;
constexpr size_t kPathMax = 1024;
enum Kind : int { kFile, kDir, kChild };

// A slot's owner is 0 when free, -1 while being written, else the pid that registered it: a forked child
// inherits the parent's slots and must leave the parent's entries alone.
std::atomic<int> owner[kSlots];
int kind[kSlots];
pid_t child[kSlots];
char paths[kSlots][kPathMax];

int Claim() {
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (owner[i].compare_exchange_strong(expected, -1)) return i;
  }
  return -1;
}

void Register(Kind k, const std::string& path, pid_t pid) {
  if (path.size() >= kPathMax) return;
  const int i = Claim();
  if (i < 0) return;
  kind[i] = k;
  child[i] = pid;
  std::memcpy(paths[i], path.c_str(), path.size() + 1);
  owner[i].store(static_cast<int>(::getpid()));
}

bool IsCrash(int sig) { return sig == SIGABRT || sig == SIGSEGV || sig == SIGBUS || sig == SIGFPE; }

void OnSignal(int sig) {
  const int me = static_cast<int>(::getpid());
  for (const int k : {kChild, kFile, kDir}) {
    for (int i = 0; i < kSlots; ++i) {
      if (owner[i].load() != me || kind[i] != k) continue;
      if (k == kChild) {
        ::kill(child[i], IsCrash(sig) ? SIGTERM : sig);  // our crash is not theirs
        while (::waitpid(child[i], nullptr, 0) < 0 && errno == EINTR) {
        }
      } else if (k == kFile) {
        ::unlink(paths[i]);
      } else {
        ::rmdir(paths[i]);
      }
    }
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

std::filesystem::path NewTempPath(const std::string& what, const std::string& suffix) {
  static std::atomic<long> counter{0};
  return std::filesystem::temp_directory_path() /
         ("frenettrack-" + what + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + suffix);
}

void OwnTempPath(const std::string& what, const std::string& suffix, std::filesystem::path* path, pid_t* maker) {
  if (!path->empty() && *maker == ::getpid()) return;
  *path = NewTempPath(what, suffix);
  RegisterTempFile(*path);
  *maker = ::getpid();
}

TempDir::TempDir(const std::string& what) {
  for (int attempt = 0;; ++attempt) {
    path_ = NewTempPath(what, "");
    if (::mkdir(path_.c_str(), 0700) == 0) break;
    // A name left by an earlier process with this pid is taken: the next number.
    if (errno != EEXIST || attempt > 1000) {
      throw RuntimeFailure("cannot create the temporary folder " + path_.string() + ": " + std::strerror(errno));
    }
  }
  RegisterTempDir(path_);
}

TempDir::~TempDir() {
  UnregisterTempFile(path_);
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

void RegisterTempFile(const std::filesystem::path& path) { Register(kFile, path.native(), 0); }
void RegisterTempDir(const std::filesystem::path& path) { Register(kDir, path.native(), 0); }
void RegisterChild(pid_t pid) { Register(kChild, "", pid); }

void UnregisterTempFile(const std::filesystem::path& path) {
  const int me = static_cast<int>(::getpid());
  for (int i = 0; i < kSlots; ++i) {
    if (owner[i].load() == me && kind[i] != kChild && path.native() == paths[i]) owner[i].store(0);
  }
}

void RemoveTempFile(const std::filesystem::path& path) {
  UnregisterTempFile(path);
  std::error_code ec;
  std::filesystem::remove(path, ec);
}

void UnregisterChild(pid_t pid) {
  const int me = static_cast<int>(::getpid());
  for (int i = 0; i < kSlots; ++i) {
    if (owner[i].load() == me && kind[i] == kChild && child[i] == pid) owner[i].store(0);
  }
}

void RemoveTempFilesOnSignal() {
  for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGABRT, SIGSEGV, SIGBUS, SIGFPE}) {
    struct sigaction was {};
    // An ignored signal stays ignored (nohup, a shell's background job): so it was meant.
    if (::sigaction(sig, nullptr, &was) == 0 && was.sa_handler == SIG_IGN) continue;
    std::signal(sig, OnSignal);
  }
}

}  // namespace ft
