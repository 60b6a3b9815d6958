// Progress of long commands on stderr: a redrawn bar on a terminal; elsewhere nothing, unless
// asked for (then one line per stage), so that a failing command's stderr is its one error line.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <string>

namespace lwv::cli {

class ProgressBar {
 public:
  ProgressBar(std::string task, bool forceLines)
      : task_(std::move(task)), tty_(::isatty(STDERR_FILENO)), lines_(forceLines && !tty_) {}
  ~ProgressBar() { finish(); }

  void update(const std::string& stage, double fraction) {
    if (!tty_) {
      if (lines_) std::fprintf(stderr, "lwv: %s: %s\n", task_.c_str(), stage.c_str());
      return;
    }
    const int width = 30, filled = static_cast<int>(fraction * width + 0.5);
    std::fprintf(stderr, "\r%s [%s%s] %3d%% %-14s", task_.c_str(), std::string(filled, '#').c_str(),
                 std::string(width - filled, ' ').c_str(), static_cast<int>(fraction * 100 + 0.5), stage.c_str());
    std::fflush(stderr);
    drawn_ = true;
  }

  void finish() {
    if (tty_ && drawn_) {
      update("done", 1.0);
      std::fputc('\n', stderr);
      drawn_ = false;
    }
  }

 private:
  std::string task_;
  bool tty_;
  bool lines_;
  bool drawn_ = false;
};

}  // namespace lwv::cli
