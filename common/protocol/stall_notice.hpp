// File: stall_notice.hpp
// When a process says that a step is stuck: once per step, after it has
// waited kStallNotice. The agents, the walkers and the lockstep store each log
// what their step waits for, so a stalled run names its cause in the right
// log, and a healthy run prints nothing.
//
//   StallNotice stall;
//   if (stall.due(step, Clock::now())) std::cerr << "step " << step << ": waiting for ...\n";
#pragma once

#include <chrono>
#include <cstdint>

namespace lamas::protocol {

inline constexpr std::chrono::seconds kStallNotice{2};

class StallNotice {
 public:
  using Clock = std::chrono::steady_clock;

  // True once for `step`, on the first call at least kStallNotice after the
  // first call that named it.
  bool due(std::uint64_t step, Clock::time_point now) {
    if (step != step_) {
      step_ = step;
      since_ = now;
      told_ = false;
    }
    if (told_ || now - since_ < kStallNotice) return false;
    told_ = true;
    return true;
  }

 private:
  std::uint64_t step_ = ~0ull;
  Clock::time_point since_;
  bool told_ = false;
};

}  // namespace lamas::protocol
