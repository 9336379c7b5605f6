// The partitioned store in simulated time (issue 14): K store partitions,
// each its own node and disk. Lockstep over 1 to 4 partitions, with and
// without walkers, ends with the in-process table; a partition crashed after
// its checkpoint recovers bit-identically; a crashed referee continues from
// partition 0's checkpoint; every invariant holds under all faults (partition
// and referee crashes among them); the locality assignment keeps each
// walker's updates on one partition when there are enough walkers.
#include <gtest/gtest.h>

#include "common/sim/fault_plan.hpp"
#include "common/sim/sim_rng.hpp"
#include "tests/sim/sim_support.hpp"

namespace lamas::sim {
namespace {

using protocol::RunMode;
using testing::SmallRun;

SimConfig Partitioned(RunMode mode, const char* faults, int stores, int walkers, int episodes = 20) {
  SimConfig config = SmallRun(mode, ParseFaults(faults), episodes, walkers);
  config.stores = stores;
  return config;
}

bool Said(const ScheduleResult& r, const std::string& who, const std::string& what) {
  for (const std::string& line : r.trace) {
    if (line.find(who) != std::string::npos && line.find(what) != std::string::npos) return true;
  }
  return false;
}

TEST(Partitions, FaultFreeLockstepOverOneToFourPartitionsEndsWithTheInProcessTable) {
  for (int stores = 1; stores <= 4; ++stores) {
    for (int walkers : {0, 1, 3}) {
      const SimConfig config = Partitioned(RunMode::kLockstep, "none", stores, walkers);
      const Reference reference = RunReference(config);
      const ScheduleResult r = RunSchedule(config, reference, 1);
      ASSERT_TRUE(r.passed) << stores << " stores, " << walkers << " walkers: " << r.report();
      EXPECT_EQ(r.table_sha256, reference.table_sha256) << stores << " stores, " << walkers << " walkers";
      EXPECT_EQ(r.steps, reference.steps);
      if (walkers == 0) {
        EXPECT_GT(r.store_own_dummy_updates, 0u);
      }
    }
  }
}

TEST(Partitions, LockstepOverTwoToFourPartitionsKeepsEveryInvariantUnderAllFaults) {
  for (int stores : {2, 3, 4}) {
    const SimConfig config = Partitioned(RunMode::kLockstep, "all", stores, 3);
    const Reference reference = RunReference(config);
    FaultCounts faults;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const ScheduleResult r = RunSchedule(config, reference, seed);
      ASSERT_TRUE(r.passed) << stores << " stores: " << r.report();
      faults += r.faults;
    }
    EXPECT_GT(faults.crashes, 0u);
    EXPECT_GT(faults.partitions, 0u);
  }
}

TEST(Partitions, AsyncOverThreePartitionsKeepsEveryInvariantUnderAllFaults) {
  const SimConfig config = Partitioned(RunMode::kAsync, "all", 3, 3);
  const Reference reference = RunReference(config);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const ScheduleResult r = RunSchedule(config, reference, seed);
    ASSERT_TRUE(r.passed) << r.report();
    EXPECT_GT(r.store_applied, 0u);
  }
}

// Async agents that act ahead of the store's table (--max-staleness 8: their
// own updates held by their replicas, TableReplica::apply_own) keep every
// invariant under every fault, over one and two partitions.
TEST(Partitions, AsyncAgentsAheadOfTheStoresTableKeepEveryInvariantUnderAllFaults) {
  for (int stores : {1, 2}) {
    SimConfig config = Partitioned(RunMode::kAsync, "all", stores, 3);
    config.max_staleness = 8;
    const Reference reference = RunReference(config);
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const ScheduleResult r = RunSchedule(config, reference, seed);
      ASSERT_TRUE(r.passed) << "stores " << stores << ": " << r.report();
      EXPECT_GT(r.steps, 0u);
    }
  }
}

// A partition killed right after its checkpoint of step 30 (its pending step
// announced to the others, not yet applied) comes back from it and the run
// ends with the in-process table; so does one killed with no walker live,
// where the partitions compute the dummy groups themselves.
TEST(Partitions, APartitionKilledAfterItsCheckpointRecoversBitIdentically) {
  for (int walkers : {0, 3}) {
    for (int index : {0, 2}) {
      SimConfig config = Partitioned(RunMode::kLockstep, "none", 3, walkers);
      config.keep_trace = true;
      FaultPlan plan;
      plan.step_crashes = {StepCrash{.step = 30, .target = Target::kStore, .index = index, .down_for = Ms(700)}};
      config.plan = plan;
      const Reference reference = RunReference(config);
      const ScheduleResult r = RunSchedule(config, reference, 1);
      ASSERT_TRUE(r.passed) << "store-" << index << ", " << walkers << " walkers: " << r.report();
      EXPECT_EQ(r.faults.crashes, 1u);
      EXPECT_EQ(r.faults.restarts, 1u);
      EXPECT_EQ(r.table_sha256, reference.table_sha256);
      EXPECT_TRUE(Said(r, "store-" + std::to_string(index), "log: resumed run")) << r.report();
    }
  }
}

// The steps to crash at: mid-episode, an episode's last step (the referee
// dies before it reports the episode), and the step after it (partition 0
// may hold the episode without the referee's entropies).
std::vector<std::uint64_t> CrashSteps(const Reference& reference) {
  const auto ends = static_cast<std::uint64_t>(reference.episodes.at(0).steps + reference.episodes.at(1).steps);
  return {25, ends - 1, ends};
}

// Issue 14: the referee of a lockstep run over 2 or 3 partitions, crashed
// (the simulator's SIGKILL) right after a partition's checkpoint of a step,
// comes back from partition 0's checkpoint (the run position, its pending
// step with the Transition it had sent, and the episode log) and the run
// ends with the uninterrupted run's table and every episode's record; the
// run's checks compare both with the in-process run.
TEST(Partitions, ARefereeKilledMidRunResumesFromPartitionZerosCheckpointWithTheUninterruptedTable) {
  for (int stores : {2, 3}) {
    for (int walkers : {0, 3}) {
      SimConfig config = Partitioned(RunMode::kLockstep, "none", stores, walkers);
      config.keep_trace = true;
      const Reference reference = RunReference(config);
      for (std::uint64_t step : CrashSteps(reference)) {
        FaultPlan plan;
        plan.step_crashes = {StepCrash{.step = step, .target = Target::kReferee}};
        config.plan = plan;
        const ScheduleResult r = RunSchedule(config, reference, 1);
        const std::string what = std::to_string(stores) + " stores, " + std::to_string(walkers) +
                                 " walkers, killed at step " + std::to_string(step);
        ASSERT_TRUE(r.passed) << what << ": " << r.report();
        EXPECT_EQ(r.faults.restarts, 1u) << what;
        EXPECT_EQ(r.table_sha256, reference.table_sha256) << what;
        EXPECT_EQ(r.steps, reference.steps) << what;
        EXPECT_TRUE(Said(r, "referee", "log: resuming run")) << what << ": " << r.report();
      }
    }
  }
}

// The referee and partition 0, which holds the run position, crashed at once:
// partition 0 resumes its part and position from its checkpoint, the referee
// from the same file, and the run is the uninterrupted one.
TEST(Partitions, ARefereeKilledTogetherWithPartitionZeroResumesWithTheUninterruptedTable) {
  for (int stores : {2, 3}) {
    SimConfig config = Partitioned(RunMode::kLockstep, "none", stores, 3);
    const Reference reference = RunReference(config);
    for (std::uint64_t step : CrashSteps(reference)) {
      FaultPlan plan;
      plan.step_crashes = {StepCrash{.step = step, .target = Target::kStore, .index = 0, .down_for = Ms(500)},
                           StepCrash{.step = step, .target = Target::kReferee}};
      config.plan = plan;
      const ScheduleResult r = RunSchedule(config, reference, 1);
      ASSERT_TRUE(r.passed) << stores << " stores, killed at step " << step << ": " << r.report();
      EXPECT_EQ(r.faults.restarts, 2u);
      EXPECT_EQ(r.table_sha256, reference.table_sha256);
    }
  }
}

// The fault plans of a partitioned lockstep run crash its referee too (before
// issue 14's recovery they left it out); an async referee still never crashes.
TEST(Partitions, FaultPlansOfAPartitionedLockstepRunCrashItsReferee) {
  for (int stores : {2, 3}) {
    for (RunMode mode : {RunMode::kLockstep, RunMode::kAsync}) {
      const Topology topology{.agents = 2, .walkers = 3, .stores = stores, .mode = mode};
      int referee_crashes = 0;
      for (std::uint64_t seed = 1; seed <= 50; ++seed) {
        SimRng rng(seed);
        for (const PlannedCrash& c : MakeFaultPlan(ParseFaults("all"), topology, Ms(5000), rng).crashes) {
          referee_crashes += c.target == Target::kReferee ? 1 : 0;
        }
      }
      if (mode == RunMode::kLockstep) {
        EXPECT_GT(referee_crashes, 0) << stores << " stores";
      } else {
        EXPECT_EQ(referee_crashes, 0) << stores << " stores, async";
      }
    }
  }
}

// Only the first steps, before every walker's first heartbeat reached
// partition 0 (the assignment then still gives one walker both partitions),
// leave a walker's home: 200 episodes send no more updates off home than the
// first 20 do, and under 5% of their walker updates (measured: 3,154 updates
// in the first steps, 2.7%; 1.2% before the agents answered a step ahead of
// the store, when fewer steps were played before those heartbeats).
TEST(Partitions, LocalityAssignmentKeepsEachWalkersUpdatesOnOnePartitionWhenWalkersSuffice) {
  const SimConfig enough = Partitioned(RunMode::kLockstep, "none", 2, 4, /*episodes=*/200);
  const ScheduleResult a = RunSchedule(enough, RunReference(enough), 1);
  ASSERT_TRUE(a.passed) << a.report();
  const SimConfig first = Partitioned(RunMode::kLockstep, "none", 2, 4, /*episodes=*/20);
  const ScheduleResult f = RunSchedule(first, RunReference(first), 1);
  ASSERT_TRUE(f.passed) << f.report();
  EXPECT_GT(a.walker_updates, 5 * f.walker_updates);
  EXPECT_LE(a.walker_updates_off_home, f.walker_updates_off_home);
  EXPECT_LT(static_cast<double>(a.walker_updates_off_home), 0.05 * static_cast<double>(a.walker_updates));
  // Two walkers for four partitions: each serves two, so some updates leave its home.
  const SimConfig few = Partitioned(RunMode::kLockstep, "none", 4, 2);
  const ScheduleResult b = RunSchedule(few, RunReference(few), 1);
  ASSERT_TRUE(b.passed) << b.report();
  EXPECT_GT(b.walker_updates_off_home, 0u);
  EXPECT_LT(b.walker_updates_off_home, b.walker_updates);
}

}  // namespace
}  // namespace lamas::sim
