// File: progress.hpp
// A progress bar on stderr for long runs: units done, rate and time left. It draws
// only when stderr is a terminal and the user did not ask for --quiet, so logs and
// CI output stay clean. Thread-safe: workers call advance().
#pragma once

#include <atomic>
#include <mutex>
#include <string>

#include "common/experiments/resource_usage.hpp"

namespace lamas {

class ProgressBar {
 public:
  ProgressBar(std::string label, long total, bool enabled);
  ~ProgressBar();
  void advance(long units = 1);

  static bool StderrIsTerminal();

 private:
  void draw(long done);

  std::string label_;
  long total_;
  bool enabled_;
  std::atomic<long> done_{0};
  std::mutex mutex_;
  double last_draw_ = -1.0;
  Stopwatch clock_;
};

}  // namespace lamas
