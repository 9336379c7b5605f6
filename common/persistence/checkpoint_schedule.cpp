#include "common/persistence/checkpoint_schedule.hpp"

#include <cmath>
#include <string>

#include "common/core/error.hpp"

namespace lamas {
namespace {

// A year bounds the interval so the conversion to Clock::duration cannot overflow.
constexpr double kMaxSeconds = 365.0 * 24 * 3600;

CheckpointSchedule::Clock::duration ToDuration(double seconds) {
  if (!(std::isfinite(seconds) && seconds >= 0.0 && seconds <= kMaxSeconds)) {
    throw UsageError("checkpoint interval: every_seconds must be in [0, " +
                     std::to_string(static_cast<long long>(kMaxSeconds)) + "], got " +
                     std::to_string(seconds));
  }
  return std::chrono::duration_cast<CheckpointSchedule::Clock::duration>(
      std::chrono::duration<double>(seconds));
}

}  // namespace

CheckpointSchedule::CheckpointSchedule(std::uint64_t every_steps, double every_seconds,
                                       Clock::time_point start, std::uint64_t start_step)
    : every_steps_(every_steps),
      every_(ToDuration(every_seconds)),
      last_step_(start_step),
      last_time_(start) {}

bool CheckpointSchedule::due(std::uint64_t step, Clock::time_point now) const {
  if (every_steps_ > 0 && step >= last_step_ + every_steps_) return true;
  return every_.count() > 0 && now - last_time_ >= every_;
}

void CheckpointSchedule::mark(std::uint64_t step, Clock::time_point now) {
  last_step_ = step;
  last_time_ = now;
}

}  // namespace lamas
