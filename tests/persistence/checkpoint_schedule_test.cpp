#include "common/persistence/checkpoint_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/core/error.hpp"

namespace lamas {
namespace {

using Clock = CheckpointSchedule::Clock;
using std::chrono::milliseconds;

const Clock::time_point kT0{};

TEST(CheckpointSchedule, StepIntervalFiresEveryNSteps) {
  CheckpointSchedule schedule(/*every_steps=*/100, /*every_seconds=*/0, kT0);
  EXPECT_FALSE(schedule.due(99, kT0 + std::chrono::hours(10)));
  EXPECT_TRUE(schedule.due(100, kT0));
  schedule.mark(100, kT0);
  EXPECT_FALSE(schedule.due(199, kT0));
  EXPECT_TRUE(schedule.due(200, kT0));
}

TEST(CheckpointSchedule, TimeIntervalFiresAfterTheSecondsPass) {
  CheckpointSchedule schedule(/*every_steps=*/0, /*every_seconds=*/2.5, kT0);
  EXPECT_FALSE(schedule.due(1'000'000, kT0 + milliseconds(2499)));
  EXPECT_TRUE(schedule.due(0, kT0 + milliseconds(2500)));
  schedule.mark(7, kT0 + milliseconds(3000));
  EXPECT_FALSE(schedule.due(8, kT0 + milliseconds(5499)));
  EXPECT_TRUE(schedule.due(8, kT0 + milliseconds(5500)));
}

TEST(CheckpointSchedule, WhicheverComesFirst) {
  CheckpointSchedule schedule(/*every_steps=*/10, /*every_seconds=*/1.0, kT0, /*start_step=*/50);
  EXPECT_FALSE(schedule.due(59, kT0 + milliseconds(999)));
  EXPECT_TRUE(schedule.due(60, kT0));
  EXPECT_TRUE(schedule.due(51, kT0 + milliseconds(1000)));
}

TEST(CheckpointSchedule, BothZeroMeansNever) {
  CheckpointSchedule schedule(0, 0.0, kT0);
  EXPECT_FALSE(schedule.enabled());
  EXPECT_FALSE(schedule.due(~std::uint64_t{0}, kT0 + std::chrono::hours(1000)));
}

TEST(CheckpointSchedule, NegativeOrNonFiniteSecondsAreRefused) {
  EXPECT_THROW(CheckpointSchedule(1, -1.0, kT0), UsageError);
  EXPECT_THROW(CheckpointSchedule(1, NAN, kT0), UsageError);
  EXPECT_THROW(CheckpointSchedule(1, INFINITY, kT0), UsageError);
}

}  // namespace
}  // namespace lamas
