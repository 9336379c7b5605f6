// File: signal_stop.hpp
// Clean SIGINT/SIGTERM shutdown without work in a signal handler (style
// anchor 12): the constructor blocks both signals in the calling thread, and a
// dedicated thread sigwait()s for them and runs `on_signal` (typically
// WaitSetLoop::stop). Construct it in main() before any DDS entity, so the
// threads Fast DDS starts inherit the blocked mask and never take the signal.
//
//   lamas::dds::SignalStop signals([&] { loop.stop(); });
#pragma once

#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <functional>
#include <thread>

namespace lamas::dds {

class SignalStop {
 public:
  explicit SignalStop(std::function<void()> on_signal);
  ~SignalStop();  // restores the signal mask
  SignalStop(const SignalStop&) = delete;
  SignalStop& operator=(const SignalStop&) = delete;

  // The signal that arrived (0 while none has).
  int received() const { return received_.load(); }

 private:
  std::function<void()> on_signal_;
  sigset_t previous_mask_;
  std::atomic<int> received_{0};
  std::atomic<bool> closing_{false};
  std::thread thread_;
};

}  // namespace lamas::dds
