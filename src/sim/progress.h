#pragma once
// Progress of long runs on stderr: a self-updating line on a terminal, a line per 10 %
// otherwise (CI logs), nothing when quiet. Thread-safe.
#include <cstdio>
#include <mutex>
#include <string>
#include <unistd.h>

namespace hongsim {

class Progress {
 public:
  Progress(std::string label, int total, bool quiet = false)
      : label_(std::move(label)), total_(total), quiet_(quiet), tty_(isatty(fileno(stderr))) {}
  void advance(int n = 1) {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ += n;
    if (quiet_ || total_ <= 0) return;
    const int percent = 100 * done_ / total_;
    if (tty_) {
      std::fprintf(stderr, "\r%s: %d/%d (%d%%)%s", label_.c_str(), done_, total_, percent,
                   done_ >= total_ ? "\n" : "");
    } else if (percent / 10 != last_decile_) {
      last_decile_ = percent / 10;
      std::fprintf(stderr, "%s: %d/%d (%d%%)\n", label_.c_str(), done_, total_, percent);
    }
    std::fflush(stderr);
  }

 private:
  std::string label_;
  int total_, done_ = 0, last_decile_ = -1;
  bool quiet_, tty_;
  std::mutex mutex_;
};

}  // namespace hongsim
