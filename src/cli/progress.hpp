// A one-line progress bar on stderr, drawn only when stderr is a terminal.
#pragma once

#include <cstdio>
#include <string>
#include <unistd.h>

namespace mot3d::cli {

class Progress {
 public:
  Progress(std::string what, int total, bool quiet = false)
      : what_(std::move(what)), total_(total), enabled_(!quiet && ::isatty(2)) {}
  void update(int done, const std::string& note = "") {
    if (!enabled_ || total_ <= 0) return;
    const int width = 30, filled = width * done / total_;
    std::fprintf(stderr, "\r%s [%s%s] %d/%d %s   ", what_.c_str(), std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), done, total_, note.c_str());
    if (done >= total_) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  std::string what_;
  int total_;
  bool enabled_;
};

}  // namespace mot3d::cli
