#pragma once
// A progress line for long work (runs done of total, failures so far, ETA), rewritten in place on a
// terminal and never written anywhere else, so logs and pipes stay quiet.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "common/format.h"

namespace ft {

class ProgressLine {
 public:
  /// `what`: the command ("eval"); `unit`: what is counted ("runs"); `at_most`: `total` is an upper
  /// bound (a search that may stop early), and so is the ETA; `failed`: what the failures are ("failed",
  /// "runs failed"). `terminal`: whether to write at all (default: stderr is a terminal).
  ProgressLine(std::string what, std::string unit, long total, bool at_most = false, std::string failed = "failed",
               bool terminal = ::isatty(STDERR_FILENO) == 1)
      : what_(std::move(what)), unit_(std::move(unit)), failed_(std::move(failed)), total_(total), at_most_(at_most),
        terminal_(terminal), start_(std::chrono::steady_clock::now()) {}
  ~ProgressLine() { Finish(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// "eval: 37/360 runs, 2 failed, 1m05s, ETA 9m30s" (the ETA from the mean time per unit so far);
  /// at most: "tune mpc: 12/49 trials at most, 0 runs failed, 1m05s, ETA at most 3m10s".
  std::string Text(long done, long failed, double elapsed_s) const {
    const char* bound = at_most_ ? " at most" : "";
    std::string t = what_ + ": " + std::to_string(done) + "/" + std::to_string(total_) + " " + unit_ + bound + ", " +
                    std::to_string(failed) + " " + failed_ + ", " + Duration(elapsed_s);
    if (done > 0 && done < total_) {
      t += std::string(", ETA") + bound + " " +
           Duration(elapsed_s / static_cast<double>(done) * static_cast<double>(total_ - done));
    }
    return t;
  }

  void Update(long done, long failed) {
    if (!terminal_) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const std::string t = Text(done, failed, elapsed);
    std::fprintf(stderr, "\r%s\033[K", t.c_str());  // \033[K: clear what a longer line left
    std::fflush(stderr);
    shown_ = true;
  }
  /// Clears the line (the command's own output follows).
  void Finish() {
    if (!shown_) return;
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    shown_ = false;
  }

 private:
  std::string what_, unit_, failed_;
  long total_;
  bool at_most_, terminal_, shown_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace ft
