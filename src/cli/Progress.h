// A progress line on a terminal (stderr); nothing in a log or under --quiet.
#pragma once

#include <unistd.h>

#include <iostream>
#include <mutex>
#include <string>

#include "cli/CommonOptions.h"

namespace spacearm::cli {

class ProgressLine {
 public:
  // Nothing under --quiet.
  ProgressLine() : tty_(::isatty(2) != 0 && !quiet()) {}
  // Called from several threads at once; ("", "idle") from a thread out of work is not shown.
  void operator()(const std::string& what, const std::string& stage) {
    if (!tty_ || stage == "idle") return;
    std::lock_guard<std::mutex> lock(mutex_);
    std::cerr << "\r\033[K" << what << ": " << stage << std::flush;
  }
  // Clears the line, before other output.
  void done() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (tty_) std::cerr << "\r\033[K";
  }

 private:
  bool tty_;
  std::mutex mutex_;
};

}  // namespace spacearm::cli
