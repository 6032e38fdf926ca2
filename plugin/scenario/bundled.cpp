#include "plugin/scenario/bundled.h"

#include <optional>

#include "common/errors.h"
#include "common/version.h"
#include "policy/controller_registry.h"

namespace ft {

std::filesystem::path ExecutableDir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

namespace {

std::filesystem::path& BundledRoot() {
  static std::filesystem::path root;
  return root;
}

// Where bundled data is looked for: the root set by SetBundledRoot, an installed binary's
// share/frenettrack, then the source tree the binary sits in (build/ inside the repository), then the
// one it was built from.
std::optional<std::filesystem::path> FindBundled(const std::string& relative) {
  std::error_code ec;
  const std::filesystem::path exe = ExecutableDir();
  for (const std::filesystem::path& root : {BundledRoot(), exe / ".." / "share" / "frenettrack", exe / "..",
                                            std::filesystem::path(kSourceDir)}) {
    if (root.empty()) continue;
    const auto candidate = (root / relative).lexically_normal();
    if (std::filesystem::exists(candidate, ec)) return candidate;
  }
  return std::nullopt;
}

// Shown relative to the working directory when it is below it, as a user would type it.
std::filesystem::path Shown(const std::filesystem::path& found) {
  std::error_code ec;
  const auto rel = std::filesystem::relative(found, ec);
  return (!ec && !rel.empty() && rel.native().rfind("..", 0) != 0) ? rel : found;
}

}  // namespace

void SetBundledRoot(const std::filesystem::path& root) { BundledRoot() = root; }

std::filesystem::path BundledFile(const std::string& relative) {
  const auto found = FindBundled(relative);
  if (!found) {
    throw RuntimeFailure("bundled file " + relative + " not found in share/frenettrack or next to the binary, or in " +
                         kSourceDir);
  }
  return Shown(*found);
}

std::string BundledPolicy(const std::string& controller) {
  const ControllerInfo* info = ControllerRegistry::Global().Find(controller);
  const auto found = info && !info->bundled_policy.empty() ? FindBundled(info->bundled_policy) : std::nullopt;
  return found ? Shown(*found).string() : "";
}
}  // namespace ft
