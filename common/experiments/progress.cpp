#include "common/experiments/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace lamas {

bool ProgressBar::StderrIsTerminal() { return isatty(STDERR_FILENO) == 1; }

ProgressBar::ProgressBar(std::string label, long total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled && total > 0) {}

ProgressBar::~ProgressBar() {
  if (!enabled_) return;
  draw(done_.load());
  std::fputc('\n', stderr);
}

void ProgressBar::advance(long units) {
  const long done = done_.fetch_add(units) + units;
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const double now = clock_.seconds();
  if (now - last_draw_ < 0.2 && done < total_) return;  // at most five redraws a second
  last_draw_ = now;
  draw(done);
}

void ProgressBar::draw(long done) {
  const int width = 30;
  const double fraction = static_cast<double>(done) / static_cast<double>(total_);
  const int filled = static_cast<int>(fraction * width);
  const double elapsed = clock_.seconds();
  const double left = done > 0 ? elapsed * (total_ - done) / done : 0.0;
  std::fprintf(stderr, "\r%s [%.*s%*s] %ld/%ld  %.0fs elapsed, %.0fs left ", label_.c_str(),
               filled, "##############################", width - filled, "", done, total_, elapsed,
               left);
  std::fflush(stderr);
}

}  // namespace lamas
