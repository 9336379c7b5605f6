// The store's checks on each batch (common/protocol/store_core.hpp): empty and
// oversized batches are refused by their own counters, and in lockstep a
// stale batch is still checked update by update, so bad input is counted by
// kind whatever step it names, and only its good updates count as duplicates.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/automata/s_model.hpp"
#include "common/games/registry.hpp"
#include "common/protocol/stall_notice.hpp"
#include "common/protocol/store_core.hpp"
#include "common/protocol/table_replica.hpp"

namespace lamas::protocol {}
namespace lamas::net::testing {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

class StoreChecks : public ::testing::Test {
 protected:
  StoreChecks() : spec_(MakeRunSpec(LoadGame("gg1"), RunConfig{}, /*seed=*/1, RunMode::kAsync, /*run_id=*/7)),
                  table_(*spec_.game), changed_(NumShards(spec_), 0) {}

  wire::ReinforcementBatch batch(std::size_t n, double beta = 0.5) const {
    wire::ReinforcementBatch b;
    b.run_id(spec_.run_id);
    b.game_hash(spec_.game_hash);
    for (std::size_t i = 0; i < n; ++i) {
      wire::Reinforcement r;
      r.automaton(static_cast<std::uint32_t>(i % spec_.total_automata));
      r.action(0);
      r.beta(beta);
      b.reinforcements().push_back(r);
    }
    return b;
  }

  RunSpec spec_;
  ProbabilityTable table_;
  StoreCounters counters_;
  std::vector<std::uint8_t> changed_;
};

TEST_F(StoreChecks, EmptyBatchIsRejectedAsEmpty) {
  EXPECT_EQ(ApplyBatch(spec_, SeatOf(spec_, 0), batch(0), table_, counters_, changed_), 0u);
  EXPECT_EQ(counters_.empty_batch, 1u);
  EXPECT_EQ(counters_.rejected(), 1u);
}

TEST_F(StoreChecks, BatchPastTheLimitIsRejectedWholeAndOneAtTheLimitApplied) {
  EXPECT_EQ(ApplyBatch(spec_, SeatOf(spec_, 0), batch(BatchLimit(spec_) + 1), table_, counters_, changed_), 0u);
  EXPECT_EQ(counters_.oversized_batch, 1u);
  EXPECT_EQ(ApplyBatch(spec_, SeatOf(spec_, 0), batch(BatchLimit(spec_)), table_, counters_, changed_), BatchLimit(spec_));
  EXPECT_EQ(counters_.rejected(), 1u);
}

TEST_F(StoreChecks, StaleLockstepBatchIsCountedByKindAndItsGoodUpdatesAsDuplicates) {
  spec_.mode = RunMode::kLockstep;
  DummyLayout layout(spec_);
  LockstepCollector collector(spec_, SeatOf(spec_, 0), layout, table_);
  wire::Tick tick;
  tick.run_id(spec_.run_id);
  tick.step(0);
  tick.old_state(EpisodeStart(spec_, 0));
  tick.dummies_act(false);
  collector.on_tick(tick);
  // Step 0's expected updates arrive and are applied: the store is at step 1.
  std::vector<AutomatonId> expected;
  ExpectedUpdates(table_, tick.old_state(), layout.acting(tick.old_state(), false), layout, expected);
  wire::ReinforcementBatch step0 = batch(0);
  for (AutomatonId id : expected) {
    wire::Reinforcement r;
    r.automaton(static_cast<std::uint32_t>(id));
    r.action(0);
    r.beta(0.5);
    step0.reinforcements().push_back(r);
  }
  collector.on_batch(step0, counters_);
  ASSERT_TRUE(collector.try_apply(table_, counters_));
  ASSERT_EQ(collector.step(), 1u);
  // A stale step-0 batch: one good update, one NaN, one unknown automaton.
  wire::ReinforcementBatch stale = batch(1);
  stale.reinforcements().push_back(batch(1, std::numeric_limits<double>::quiet_NaN()).reinforcements()[0]);
  wire::Reinforcement unknown = batch(1).reinforcements()[0];
  unknown.automaton(spec_.total_automata);
  stale.reinforcements().push_back(unknown);
  const std::uint64_t applied = counters_.applied;
  collector.on_batch(stale, counters_);
  EXPECT_EQ(counters_.non_finite_beta, 1u);
  EXPECT_EQ(counters_.unknown_automaton, 1u);
  EXPECT_EQ(counters_.duplicates, 1u);
  EXPECT_EQ(counters_.applied, applied);
}

// Every counter's round trip is tests/protocol/store_counters_test.cpp; here,
// a checkpoint's counters by name: an unknown name (a newer store's counter)
// is ignored and a missing one is 0.
TEST(StoreCounterCheckpoint, CountersAreReadByNameUnknownOnesIgnoredMissingOnesZero) {
  proto::StoreCounters in;
  (*in.mutable_values())["empty_batch"] = 7;
  (*in.mutable_values())["counted_by_a_newer_store"] = 9;
  const StoreCounters counters = CountersFromProto(in);
  EXPECT_EQ(counters.empty_batch, 7u);
  EXPECT_EQ(counters.oversized_batch, 0u);
  EXPECT_EQ(CountersToProto(counters).values().count("counted_by_a_newer_store"), 0u);
}

TEST(TableReplicaAgentSteps, ReplicaKnowsTheNewestAgentStepsItHoldsAndIgnoresOlderCopies) {
  // Async agents wait for agent_steps (common/net/real_agent.hpp): it comes
  // from the shards applied, and an older copy of a shard does not count.
  const RunSpec spec = MakeRunSpec(LoadGame("gg1"), RunConfig{}, /*seed=*/1, RunMode::kAsync, /*run_id=*/7);
  const ProbabilityTable table(*spec.game);
  TableReplica replica(spec);
  EXPECT_EQ(replica.agent_steps(), 0u);
  ASSERT_TRUE(replica.apply(MakeShard(spec, table, 0, /*version=*/100, /*agent_steps=*/12)));
  EXPECT_EQ(replica.agent_steps(), 12u);
  ASSERT_TRUE(replica.apply(MakeShard(spec, table, 0, /*version=*/90, /*agent_steps=*/40)));  // older copy
  EXPECT_EQ(replica.agent_steps(), 12u);
  ASSERT_TRUE(replica.apply(MakeShard(spec, table, 0, /*version=*/120, /*agent_steps=*/13)));
  EXPECT_EQ(replica.agent_steps(), 13u);
}

// An async agent's own update stays in its replica over every shard of its
// automaton whose agent_next_steps entry says the store has not applied it,
// applied after the shard's values (a walker's update may come first at the
// store), and goes once one says it has; a shard of other automata keeps it.
TEST(TableReplicaOwnUpdates, AnOwnUpdateStaysOverShardsWithoutItAndGoesWithTheFirstThatHoldsIt) {
  const RunSpec spec = MakeRunSpec(LoadGame("gg1"), RunConfig{}, /*seed=*/1, RunMode::kAsync,
                                   /*run_id=*/7, /*partitions=*/2);
  ASSERT_GE(NumShards(spec), 2u);
  const LinearScheme& scheme = spec.params().scheme;
  ProbabilityTable store(*spec.game);
  TableReplica replica(spec);
  for (std::uint32_t s = 0; s < NumShards(spec); ++s)
    ASSERT_TRUE(replica.apply(MakeShard(spec, store, s, 1, 0)));
  const AutomatonId a = store.automaton(spec.game->start_state(), 0);
  ASSERT_EQ(static_cast<std::uint32_t>(a) / spec.shard_size, 0u);
  const PendingUpdate own{a, 0, 0.5};
  const auto with_own = [&](std::span<const double> p) {
    std::vector<double> v(p.begin(), p.end());
    UpdateSModel(v, own.action, own.beta, scheme);
    return v;
  };
  const auto held = [&] {
    const auto p = replica.table().probabilities(a);
    return std::vector<double>(p.begin(), p.end());
  };
  const auto shard = [&](std::uint32_t s, std::uint64_t version, std::vector<std::uint64_t> next) {
    wire::AutomatonShard out = MakeShard(spec, store, s, version, 0);
    out.agent_next_steps(std::move(next));
    return out;
  };

  replica.apply_own(/*agent=*/0, /*step=*/5, own);
  EXPECT_EQ(held(), with_own(store.probabilities(a)));
  store.update(a, 1, 0.3, scheme);                  // a walker's update, applied by the store first
  ASSERT_TRUE(replica.apply(shard(0, 2, {5, 9})));  // agent 0's step 5 not in yet
  EXPECT_EQ(held(), with_own(store.probabilities(a)));
  ASSERT_TRUE(replica.apply(shard(1, 3, {6, 9})));  // the other shard holds it: not a's
  EXPECT_EQ(replica.own_waiting(), 1u);
  EXPECT_EQ(held(), with_own(store.probabilities(a)));
  store.update(a, own.action, own.beta, scheme);  // the store applies it
  ASSERT_TRUE(replica.apply(shard(0, 4, {6, 0})));
  EXPECT_EQ(replica.own_waiting(), 0u);
  const auto p = store.probabilities(a);
  EXPECT_EQ(held(), std::vector<double>(p.begin(), p.end()));

  EXPECT_FALSE(replica.apply(shard(0, 5, {6})));  // one entry for a game of two agents
  EXPECT_EQ(replica.refused(), 1u);
}

TEST(StallNotice, IsDueOncePerStepAndOnlyAfterTheStepHasWaitedTwoSeconds) {
  StallNotice stall;
  const StallNotice::Clock::time_point t0{};
  EXPECT_FALSE(stall.due(7, t0));
  EXPECT_FALSE(stall.due(7, t0 + std::chrono::milliseconds(1999)));
  EXPECT_TRUE(stall.due(7, t0 + kStallNotice));
  EXPECT_FALSE(stall.due(7, t0 + std::chrono::seconds(60)));  // said once
  EXPECT_FALSE(stall.due(8, t0 + std::chrono::seconds(61)));  // a new step starts its own wait
  EXPECT_TRUE(stall.due(8, t0 + std::chrono::seconds(63)));
}

}  // namespace
}  // namespace lamas::net::testing
