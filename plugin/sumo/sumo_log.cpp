#include "plugin/sumo/sumo_log.h"
#include "common/temp_files.h"

#include <unistd.h>

#include <atomic>
#include <fstream>

namespace ft {
namespace {

bool StartsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

std::string WarningKind(const std::string& warning) {
  // Quoted ids out, then cut at the first detail SUMO appends (lane, edge, gap, time, decel, ...).
  std::string text;
  bool quoted = false;
  for (char c : warning) {
    if (c == '\'') {
      quoted = !quoted;
    } else if (!quoted) {
      text += c;
    }
  }
  for (const char* detail : {", lane=", ", time=", ", gap=", " on lane", " on edge", " with decel", " at the end", " because"}) {
    const size_t at = text.find(detail);
    if (at != std::string::npos) text.erase(at);
  }
  std::string kind;
  for (char c : text) {
    if (c >= '0' && c <= '9') continue;
    if (c == ' ' && (kind.empty() || kind.back() == ' ')) continue;
    kind += c;
  }
  while (!kind.empty() && (kind.back() == ' ' || kind.back() == '.' || kind.back() == ',' || kind.back() == ';')) kind.pop_back();
  // "Vehicle ; junction collision with vehicle" -> "junction collision with vehicle".
  for (const char* subject : {"Vehicle ; ", "Vehicle "}) {
    if (StartsWith(kind, subject)) kind.erase(0, std::char_traits<char>::length(subject));
  }
  const size_t gap = kind.find(" ; ");
  if (gap != std::string::npos) kind.replace(gap, 3, ": ");
  if (kind.size() > 60) kind.resize(60);
  return kind.empty() ? "other" : kind;
}

SumoLog::SumoLog(std::filesystem::path path) : path_(std::move(path)), owned_(path_.empty()) {
  if (owned_) OwnTempPath("sumo", ".log", &path_, &maker_);
}

SumoLog::~SumoLog() {
  if (owned_ && !path_.empty()) RemoveTempFile(path_);
}

void SumoLog::Restart() {
  if (owned_) OwnTempPath("sumo", ".log", &path_, &maker_);  // in a fork, a file of its own
  offset_ = 0;
  partial_.clear();
  warnings_ = 0;
  kinds_.clear();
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
    if (StartsWith(line, "Warning: ")) {
      ++warnings_;
      last_warning_ = line.substr(9);
      ++kinds_[WarningKind(last_warning_)];
    } else if (StartsWith(line, "Error: ")) {
      last_error_ = line.substr(7);
    }
    start = nl + 1;
  }
  partial_.erase(0, start);
  return warnings_;
}

}  // namespace ft
