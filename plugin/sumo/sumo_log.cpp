#include "plugin/sumo/sumo_log.h"

#include <unistd.h>

#include <atomic>
#include <fstream>

namespace ft {
namespace {

std::filesystem::path OwnLogPath() {
  static std::atomic<int> counter{0};
  return std::filesystem::temp_directory_path() /
         ("frenettrack-sumo-" + std::to_string(getpid()) + "-" + std::to_string(counter++) + ".log");
}

}  // namespace

SumoLog::SumoLog(std::filesystem::path path) : path_(std::move(path)), owned_(path_.empty()) {
  if (owned_) path_ = OwnLogPath();
}

SumoLog::~SumoLog() {
  if (owned_ && !path_.empty()) {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
}

void SumoLog::Restart() {
  offset_ = 0;
  partial_.clear();
  warnings_ = 0;
  last_warning_.clear();
  last_error_.clear();
}

long SumoLog::Poll() {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path_, ec);
  if (ec || size == offset_) return warnings_;
  if (size < offset_) Restart();  // truncated by a reload we did not see
  std::ifstream in(path_, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(offset_));
  std::string chunk(static_cast<size_t>(size - offset_), '\0');
  in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
  chunk.resize(static_cast<size_t>(in.gcount()));
  offset_ += chunk.size();
  partial_ += chunk;
  size_t start = 0;
  for (size_t nl = partial_.find('\n'); nl != std::string::npos; nl = partial_.find('\n', start)) {
    const std::string line = partial_.substr(start, nl - start);
    if (line.rfind("Warning: ", 0) == 0) {
      ++warnings_;
      last_warning_ = line.substr(9);
    } else if (line.rfind("Error: ", 0) == 0) {
      last_error_ = line.substr(7);
    }
    start = nl + 1;
  }
  partial_.erase(0, start);
  return warnings_;
}

}  // namespace ft
