// File: checkpoint_schedule.hpp
// When the store writes its next checkpoint (issue 5: "at a configurable
// interval of steps or seconds"): when `every_steps` steps have been applied or
// `every_seconds` have passed since the last checkpoint, whichever comes first.
// 0 turns a criterion off; both 0 means never. Time is passed in, so tests and
// replays need no clock.
//
// Example:
//   CheckpointSchedule schedule(/*every_steps=*/1000, /*every_seconds=*/5.0, Clock::now());
//   if (schedule.due(step, Clock::now())) { writer.write(...); schedule.mark(step, Clock::now()); }
#pragma once

#include <chrono>
#include <cstdint>

namespace lamas {

class CheckpointSchedule {
 public:
  using Clock = std::chrono::steady_clock;

  // Throws UsageError when every_seconds is negative or not finite.
  CheckpointSchedule(std::uint64_t every_steps, double every_seconds, Clock::time_point start,
                     std::uint64_t start_step = 0);

  bool enabled() const { return every_steps_ > 0 || every_.count() > 0; }
  bool due(std::uint64_t step, Clock::time_point now) const;
  // A checkpoint of `step` was written at `now` (or the run resumed from it).
  void mark(std::uint64_t step, Clock::time_point now);

 private:
  std::uint64_t every_steps_;
  Clock::duration every_;
  std::uint64_t last_step_;
  Clock::time_point last_time_;
};

}  // namespace lamas
