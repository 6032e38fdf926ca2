#pragma once
// What the libFuzzer harnesses share: a private folder laid out like the repository (the bundled networks
// and scenarios linked in), so a fuzzed file can name them by the same relative paths as the real ones.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace ft::fuzz {

/// The folder (made on first use, removed at exit): networks/ and scenarios/* link to the repository's,
/// scenarios/, policy/models/ and recording/ are real folders for the fuzzed files.
const std::filesystem::path& Workspace();

/// Writes bytes to `relative` inside the workspace and returns the full path.
std::filesystem::path Write(const std::string& relative, const std::uint8_t* data, size_t size);
std::filesystem::path Write(const std::string& relative, const std::string& text);

}  // namespace ft::fuzz
