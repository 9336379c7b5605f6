// Whole-topology schedules with the real machines: fault-free runs equal the
// in-process run, faulty ones keep design section 4's invariants, and a
// schedule is a pure function of its seed.
#include "common/sim/simulation.hpp"

#include <gtest/gtest.h>

#include "tests/sim/sim_support.hpp"

namespace lamas::sim {
namespace {

using protocol::RunMode;
using testing::SmallRun;

TEST(Simulation, FaultFreeLockstepEndsWithTheInProcessTableAndMetrics) {
  const SimConfig config = SmallRun(RunMode::kLockstep, ParseFaults("none"));
  const Reference reference = RunReference(config);
  const ScheduleResult r = RunSchedule(config, reference, 1);
  ASSERT_TRUE(r.passed) << r.report();
  EXPECT_EQ(r.table_sha256, reference.table_sha256);
  EXPECT_EQ(r.steps, reference.steps);
  EXPECT_EQ(r.faults.total(), r.faults.reordered);  // only the jitter's natural interleaving
}

TEST(Simulation, FaultFreeAsyncReportsEveryEpisodeOnceWithAValidTable) {
  const SimConfig config = SmallRun(RunMode::kAsync, ParseFaults("none"));
  const ScheduleResult r = RunSchedule(config, RunReference(config), 1);
  ASSERT_TRUE(r.passed) << r.report();
  EXPECT_GT(r.store_applied, 0u);
}

TEST(Simulation, LockstepKeepsEveryInvariantUnderAllFaults) {
  const SimConfig config = SmallRun(RunMode::kLockstep, ParseFaults("all"));
  const Reference reference = RunReference(config);
  FaultCounts faults;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const ScheduleResult r = RunSchedule(config, reference, seed);
    ASSERT_TRUE(r.passed) << r.report();
    faults += r.faults;
  }
  // The schedules really were faulty.
  EXPECT_GT(faults.crashes, 0u);
  EXPECT_GT(faults.partitions, 0u);
  EXPECT_GT(faults.duplicated, 0u);
  EXPECT_GT(faults.rogue, 0u);
}

TEST(Simulation, AsyncKeepsEveryInvariantUnderAllFaults) {
  const SimConfig config = SmallRun(RunMode::kAsync, ParseFaults("all"));
  const Reference reference = RunReference(config);
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const ScheduleResult r = RunSchedule(config, reference, seed);
    ASSERT_TRUE(r.passed) << r.report();
  }
}

// The schedules that found FOUND-1..5 (docs/simulator-defects.md), as
// `lamas simulate --faults all --episodes 50 --walkers 3 --seed S --schedules 1`
// runs them: the run's seed is the schedule's.
TEST(Simulation, SeedsThatFoundDefectsPass) {
  const std::pair<const char*, std::uint64_t> found[] = {{"gg1", 1},   {"gg1", 27}, {"gg1", 34}, {"gg1", 159},
                                                         {"gg1", 613}, {"gg1", 3270}, {"gg2", 4},  {"gg2", 7}};
  for (const auto& [game, seed] : found) {
    SimConfig config = SmallRun(RunMode::kLockstep, ParseFaults("all"), /*episodes=*/50);
    config.game = LoadGame(game);
    config.seed = seed;
    const ScheduleResult r = RunSchedule(config, RunReference(config), seed);
    EXPECT_TRUE(r.passed) << game << " " << r.report();
    EXPECT_GT(r.faults.total(), 0u) << game << " seed " << seed;
  }
}

TEST(Simulation, AScheduleReplaysExactlyFromItsSeed) {
  SimConfig config = SmallRun(RunMode::kLockstep, ParseFaults("all"), /*episodes=*/8);
  config.keep_trace = true;
  const Reference reference = RunReference(config);
  const ScheduleResult a = RunSchedule(config, reference, 5);
  const ScheduleResult b = RunSchedule(config, reference, 5);
  const ScheduleResult c = RunSchedule(config, reference, 6);
  EXPECT_EQ(a.trace, b.trace);
  EXPECT_EQ(a.events, b.events);
  EXPECT_EQ(a.simulated, b.simulated);
  EXPECT_NE(a.trace, c.trace);
}

}  // namespace
}  // namespace lamas::sim
