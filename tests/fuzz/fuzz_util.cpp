#include "tests/fuzz/fuzz_util.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>

namespace ft::fuzz {
namespace {

std::filesystem::path Make() {
  namespace fs = std::filesystem;
  const fs::path source = FT_SOURCE_DIR;
  const fs::path ws = fs::temp_directory_path() / ("frenettrack_fuzz_" + std::to_string(getpid()));
  fs::remove_all(ws);
  fs::create_directories(ws / "scenarios");
  fs::create_directories(ws / "policy/models");
  fs::create_directories(ws / "recording");
  fs::create_directories(ws / "ckpt");
  fs::create_directory_symlink(source / "networks", ws / "networks");
  for (const auto& entry : fs::directory_iterator(source / "scenarios")) {
    fs::create_symlink(entry.path(), ws / "scenarios" / entry.path().filename());
  }
  return ws;
}

}  // namespace

const std::filesystem::path& Workspace() {
  static const std::filesystem::path ws = [] {
    std::filesystem::path p = Make();
    std::atexit([] { std::error_code ec; std::filesystem::remove_all(Workspace(), ec); });
    return p;
  }();
  return ws;
}

std::filesystem::path Write(const std::string& relative, const std::uint8_t* data, size_t size) {
  const std::filesystem::path p = Workspace() / relative;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p;
}

std::filesystem::path Write(const std::string& relative, const std::string& text) {
  return Write(relative, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

}  // namespace ft::fuzz
