#pragma once
// Temporary files of this process (SUMO's copy of a thinned net, its log, generated traffic) are removed by
// their owners' destructors; an interrupting signal skips those, and so does a crash (libsumo aborts on
// its own assertions). RemoveTempFilesOnSignal makes SIGINT, SIGTERM, SIGHUP and the crash signals
// (SIGABRT, SIGSEGV, SIGBUS, SIGFPE) remove them first and then end the process as the signal would have:
// registered child processes get the signal (SIGTERM for a crash) and are waited for, then registered
// files are unlinked and registered (by then empty) folders removed.

#include <sys/types.h>

#include <filesystem>
#include <string>

namespace ft {

/// The one way this program names its temporary files: "frenettrack-<what>-<pid>-<n><suffix>" in the
/// temporary-file folder (TMPDIR, else /tmp), unique within the process. Not created: its owner creates
/// it, registers it (RegisterTempFile) and removes it (RemoveTempFile).
std::filesystem::path NewTempPath(const std::string& what, const std::string& suffix);

/// Makes `*path` a new registered name (NewTempPath) unless this process made it already (`*maker`: the
/// pid that did): a fork driving its own SUMO beside others then writes a file of its own, not its maker's.
void OwnTempPath(const std::string& what, const std::string& suffix, std::filesystem::path* path, pid_t* maker);

/// A new empty folder of that name, registered for removal on a signal and removed with everything in it
/// by the destructor (a forked child that ends by _exit leaves it to its parent).
/// @throws RuntimeFailure naming the folder and the reason when it cannot be made.
class TempDir {
 public:
  explicit TempDir(const std::string& what);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// Remembers `path` for removal on an interrupting signal (256 entries at once; more are not remembered).
void RegisterTempFile(const std::filesystem::path& path);
/// A folder: removed on a signal once empty (its files are their owners' to register).
void RegisterTempDir(const std::filesystem::path& path);
/// A child process that gets the signal too, and is waited for, before files and folders go.
void RegisterChild(pid_t pid);
/// Forgets `path` (call before removing it normally).
void UnregisterTempFile(const std::filesystem::path& path);
/// Forgets and removes a registered file (errors ignored: it may be gone already).
void RemoveTempFile(const std::filesystem::path& path);
void UnregisterChild(pid_t pid);
/// Installs the handlers for SIGINT, SIGTERM, SIGHUP and the crash signals. A command that handles a signal itself (train
/// stops cleanly on SIGINT/SIGTERM) installs its own handler after this one.
void RemoveTempFilesOnSignal();

}  // namespace ft
