#pragma once
// Files that are either wholly written or not there at all: write to a temporary name in the same folder,
// flush, then rename over the target (rename is atomic on POSIX file systems).

#include <filesystem>
#include <string>

namespace ft {

/// Writes `content` to `path` atomically. @throws RuntimeFailure naming the file on any I/O error.
void WriteFileAtomic(const std::filesystem::path& path, const std::string& content);

/// Removes the temporaries a WriteFileAtomic of `path` killed mid-write left behind (any process's).
void RemoveAtomicLeftovers(const std::filesystem::path& path);

}  // namespace ft
