// Protocol scenarios on fixed plans (the ordering, timing and fault cases of
// tests/net and tests/recovery, now in simulated time): each must leave the
// lockstep run bit-identical to the in-process one.
#include <gtest/gtest.h>

#include "tests/sim/sim_support.hpp"

namespace lamas::sim {
namespace {

using protocol::RunMode;
using testing::SmallRun;

ScheduleResult RunPlan(SimConfig config, FaultPlan plan, std::uint64_t seed = 1) {
  config.plan = std::move(plan);
  const Reference reference = RunReference(config);
  ScheduleResult r = RunSchedule(config, reference, seed);
  if (r.passed) {
    EXPECT_EQ(r.table_sha256, reference.table_sha256);
  }
  return r;
}

bool Said(const ScheduleResult& r, const std::string& who, const std::string& what) {
  for (const std::string& line : r.trace) {
    if (line.find(who) != std::string::npos && line.find("log: ") != std::string::npos &&
        line.find(what) != std::string::npos) {
      return true;
    }
  }
  return false;
}

// (tests/recovery's killed-agent case, in simulated time.) The referee names
// the missing agent after its 2 s timeout, and the run goes on identically
// once the agent's restart has read the store's shards.
TEST(Scenario, AgentCrashingMidRunIsNamedByTheRefereeAndTheRunGoesOnWhenItReturns) {
  FaultPlan plan;
  plan.step_crashes = {StepCrash{.step = 30, .target = Target::kAgent, .index = 1, .down_for = Ms(3500)}};
  SimConfig config = SmallRun(RunMode::kLockstep, {});
  config.keep_trace = true;
  const ScheduleResult r = RunPlan(config, plan);
  ASSERT_TRUE(r.passed) << r.report();
  EXPECT_EQ(r.faults.crashes, 1u);
  EXPECT_EQ(r.faults.restarts, 1u);
  EXPECT_TRUE(Said(r, "referee", "waiting for agent 1 (")) << r.report();
  EXPECT_TRUE(Said(r, "referee", "; going on")) << r.report();
}

// (tests/net's killed-walker case.) A walker down for longer than its 1 s
// lease loses its groups to the others and gets some back when it returns;
// lockstep stays the in-process run throughout.
TEST(Scenario, WalkerCrashingForLongerThanItsLeaseIsReassignedAwayFromAndBack) {
  FaultPlan plan;
  // Down 1.5 s (its lease is 1 s), over 100 episodes: the run is still going
  // when the walker returns (20 episodes end before it does, and nothing
  // would be given back).
  plan.step_crashes = {StepCrash{.step = 20, .target = Target::kWalker, .index = 0, .down_for = Ms(1500)}};
  SimConfig config = SmallRun(RunMode::kLockstep, {}, /*episodes=*/100);
  config.keep_trace = true;
  const ScheduleResult r = RunPlan(config, plan);
  ASSERT_TRUE(r.passed) << r.report();
  EXPECT_EQ(r.faults.crashes, 1u);
  // Away: after the crash the store writes walker-0 an empty assignment (its
  // groups go to the other two). Back: the restarted walker-0 receives groups.
  bool crashed = false, away = false, back = false;
  for (const std::string& line : r.trace) {
    if (line.find("walker-0#1 crashes") != std::string::npos) crashed = true;
    if (crashed && line.find("store#") != std::string::npos && line.find("publishes assignment (") != std::string::npos &&
        line.find(", 0)") != std::string::npos) {
      away = true;
    }
    if (away && line.find("walker-0#2 <- assignment (") != std::string::npos && line.find(", 0)") == std::string::npos) {
      back = true;
    }
  }
  EXPECT_TRUE(away) << r.report();
  EXPECT_TRUE(back) << r.report();
}

TEST(Scenario, WalkerJoiningMidRunKeepsLockstepIdentical) {
  FaultPlan plan;
  plan.joins = {Ms(80)};
  plan.last_fault = Ms(80);
  const ScheduleResult r = RunPlan(SmallRun(RunMode::kLockstep, {}, 20, /*walkers=*/1), plan);
  ASSERT_TRUE(r.passed) << r.report();
  EXPECT_EQ(r.faults.joins, 1u);
}

TEST(Scenario, WalkerLeavingMidRunHandsItsGroupsToTheOthers) {
  FaultPlan plan;
  plan.leaves = {{Ms(60), 1}, {Ms(120), 2}};
  plan.last_fault = Ms(120);
  const ScheduleResult r = RunPlan(SmallRun(RunMode::kLockstep, {}, 20, /*walkers=*/3), plan);
  ASSERT_TRUE(r.passed) << r.report();
  EXPECT_EQ(r.faults.leaves, 2u);
}

// Item 4 of issue 10: a run never depends on which walkers exist. With none
// at all the store computes every dummy group itself: the in-process
// proposed run (RunPlan compares the table; the metrics are checked too).
TEST(Scenario, ZeroWalkersLockstepIsTheInProcessProposedRun) {
  const ScheduleResult r = RunPlan(SmallRun(RunMode::kLockstep, {}, 20, /*walkers=*/0), FaultPlan{});
  ASSERT_TRUE(r.passed) << r.report();
  EXPECT_GT(r.store_own_dummy_updates, 0u);
}

// Every walker leaves mid-run and another joins later: the steps between are
// computed by the store, those after by the newcomer; the table is the same.
TEST(Scenario, EveryWalkerLeavingAndOneJoiningLaterKeepsLockstepIdentical) {
  // Step 0 comes after the simulator's 200 ms start grace; the store drops
  // the leavers after their 1 s lease; the run takes about 1.75 s.
  FaultPlan plan;
  plan.leaves = {{Ms(300), 0}, {Ms(350), 1}};
  plan.joins = {Ms(1500)};
  plan.last_fault = Ms(1500);
  const ScheduleResult r = RunPlan(SmallRun(RunMode::kLockstep, {}, 100, /*walkers=*/2), plan);
  ASSERT_TRUE(r.passed) << r.report();
  ASSERT_GT(r.finished_at, Ms(1500)) << "the run ended before the join";
  EXPECT_EQ(r.faults.leaves, 2u);
  EXPECT_EQ(r.faults.joins, 1u);
  EXPECT_GT(r.store_own_dummy_updates, 0u);
}

TEST(Scenario, StoreCrashingRightAfterTheCheckpointOfAStepResumesIdentically) {
  FaultPlan plan;
  plan.step_crashes = {StepCrash{.step = 40, .target = Target::kStore}};
  const ScheduleResult r = RunPlan(SmallRun(RunMode::kLockstep, {}), plan);
  ASSERT_TRUE(r.passed) << r.report();
  EXPECT_EQ(r.faults.crashes, 1u);
  EXPECT_EQ(r.faults.restarts, 1u);
}

TEST(Scenario, RefereeCrashingMidEpisodeResumesFromTheStoresCheckpoint) {
  FaultPlan plan;
  plan.step_crashes = {StepCrash{.step = 25, .target = Target::kReferee}};
  const ScheduleResult r = RunPlan(SmallRun(RunMode::kLockstep, {}), plan);
  ASSERT_TRUE(r.passed) << r.report();
  EXPECT_EQ(r.faults.restarts, 1u);
}

TEST(Scenario, StoreThenRefereeCrashingKeepsEveryEpisode) {
  FaultPlan plan;
  plan.step_crashes = {StepCrash{.step = 30, .target = Target::kStore},
                       StepCrash{.step = 60, .target = Target::kReferee}};
  const ScheduleResult r = RunPlan(SmallRun(RunMode::kLockstep, {}), plan);
  ASSERT_TRUE(r.passed) << r.report();
  EXPECT_EQ(r.faults.restarts, 2u);
}

TEST(Scenario, TransitionLostOnItsWayToTheStoreIsRepairedBeforeTheStepIsApplied) {
  FaultPlan plan;
  plan.losses = {PlannedLoss{.topic = Topic::kTransition, .to = Target::kStore, .number = 10}};
  const ScheduleResult r = RunPlan(SmallRun(RunMode::kLockstep, {}), plan);
  ASSERT_TRUE(r.passed) << r.report();
  EXPECT_EQ(r.faults.retransmitted, 1u);
}

TEST(Scenario, TickLostOnItsWayToAWalkerStallsTheStepUntilRepaired) {
  FaultPlan plan;
  plan.losses = {PlannedLoss{.topic = Topic::kTick, .to = Target::kWalker, .to_index = 0, .number = 3}};
  const ScheduleResult r = RunPlan(SmallRun(RunMode::kLockstep, {}), plan);
  ASSERT_TRUE(r.passed) << r.report();
}

TEST(Scenario, StorePartitionedFromEveryWalkerLongerThanTheLeaseWaitsAndStaysIdentical) {
  FaultPlan plan;
  for (int w = 0; w < 3; ++w) {
    plan.partitions.push_back(PlannedPartition{.from = Ms(200), .until = Ms(2700), .a = Target::kStore,
                                               .b = Target::kWalker, .b_index = w});
  }
  plan.last_fault = Ms(2700);
  const ScheduleResult r = RunPlan(SmallRun(RunMode::kLockstep, {}), plan);
  ASSERT_TRUE(r.passed) << r.report();
  EXPECT_EQ(r.faults.partitions, 3u);
}

TEST(Scenario, AsyncStorePowerLossLosesOnlyUnsyncedWorkAndTheRunCompletes) {
  FaultPlan plan;
  plan.crashes = {PlannedCrash{.at = Ms(400), .target = Target::kStore, .down_for = Ms(300), .power_loss = true}};
  plan.last_fault = Ms(700);
  SimConfig config = SmallRun(RunMode::kAsync, {});
  config.plan = plan;
  const ScheduleResult r = RunSchedule(config, RunReference(config), 1);
  ASSERT_TRUE(r.passed) << r.report();
  EXPECT_EQ(r.faults.power_losses, 1u);
}

}  // namespace
}  // namespace lamas::sim
