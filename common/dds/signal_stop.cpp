#include "common/dds/signal_stop.hpp"

#include "common/core/error.hpp"

namespace lamas::dds {
namespace {

sigset_t StopSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

}  // namespace

SignalStop::SignalStop(std::function<void()> on_signal) : on_signal_(std::move(on_signal)) {
  const sigset_t set = StopSignals();
  LAMAS_CHECK(pthread_sigmask(SIG_BLOCK, &set, &previous_mask_) == 0, "block SIGINT/SIGTERM");
  thread_ = std::thread([this, set] {
    for (;;) {
      int signal = 0;
      if (sigwait(&set, &signal) != 0 || closing_.load()) return;
      received_.store(signal);
      on_signal_();
    }
  });
}

SignalStop::~SignalStop() {
  // Wake the sigwait() with a signal aimed at that thread only.
  closing_.store(true);
  pthread_kill(thread_.native_handle(), SIGTERM);
  thread_.join();
  pthread_sigmask(SIG_SETMASK, &previous_mask_, nullptr);
}

}  // namespace lamas::dds
