// The partitioned store's core (issue 14; common/protocol/partition_map.hpp):
// shards hold whole states, partitions cover the table in order, the flag
// i/K parses or is refused by name, the locality assignment keeps a walker on
// one partition when the walker count allows, a replica of a partitioned
// lockstep run only ever holds one whole table version, a partition's store
// refuses what another partition owns, and a resumed partition refuses a
// checkpoint whose pending step it could not hold.
#include <gtest/gtest.h>

#include "common/core/error.hpp"
#include "common/games/registry.hpp"
#include "common/protocol/assignment.hpp"
#include "common/protocol/machines.hpp"
#include "common/protocol/partition_map.hpp"
#include "common/protocol/run_position.hpp"
#include "common/protocol/store_core.hpp"
#include "common/protocol/table_replica.hpp"
#include "tests/protocol/tick_of.hpp"

namespace lamas::protocol {
namespace {

RunSpec PartitionedGG1(int partitions, RunMode mode = RunMode::kLockstep) {
  RunConfig config;
  config.algorithm = "proposed";
  return MakeRunSpec(LoadGame("gg1"), config, /*seed=*/1, mode, /*run_id=*/9, partitions);
}

TEST(PartitionMap, ShardsHoldWholeStatesAndThePartitionsCoverTheTableInOrder) {
  for (int k = 1; k <= 4; ++k) {
    const RunSpec spec = PartitionedGG1(k);
    const ProbabilityTable table(*spec.game);
    const PartitionMap map(spec);
    ASSERT_EQ(map.partitions(), k);
    EXPECT_EQ(spec.shard_size % 2, 0u) << "GG1 has two agents: a shard holds whole states";
    std::uint32_t next = 0;
    for (int p = 0; p < k; ++p) {
      const AutomatonRange r = map.automata(p);
      EXPECT_EQ(r.first, next) << "partition " << p << " of " << k;
      EXPECT_GT(r.size(), 0u);
      for (std::uint32_t a = r.first; a < r.end; ++a) ASSERT_EQ(map.owner(a), p);
      next = r.end;
    }
    EXPECT_EQ(next, static_cast<std::uint32_t>(table.num_automata()));
    // Both agents' automata of a state have one owner.
    for (AutomatonId a = 0; a < table.num_automata(); a += 2) {
      ASSERT_EQ(map.owner(static_cast<std::uint32_t>(a)), map.owner(static_cast<std::uint32_t>(a + 1)));
    }
  }
}

TEST(PartitionMap, OnePartitionKeepsTheDatagramShardSizeAndFiveAgentsGetWholeStateShards) {
  EXPECT_EQ(PartitionedShardSize(200000, 2, 1, 4), ShardSizeFor(4));
  EXPECT_EQ(PartitionedShardSize(200000, 5, 2, 4), 1875u);  // 1,878 rounded down to whole states
  EXPECT_EQ(PartitionedShardSize(120, 2, 4, 4), 30u);
  EXPECT_EQ(PartitionedShardSize(200000, 2, 1, 9), ShardSizeFor(9));
}

TEST(PartitionMap, MorePartitionsThanStatesAreRefusedByTheStoresFlag) {
  try {
    PartitionedShardSize(/*total_automata=*/4, /*num_agents=*/2, /*partitions=*/3,
                         /*max_actions=*/4);
    FAIL() << "three partitions of two states";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--stores 3"), std::string::npos) << e.what();
  }
}

TEST(PartitionMap, PartitionFlagParsesIOfKAndRefusesTheRestByName) {
  const PartitionId id = ParsePartition("1/4", "--partition");
  EXPECT_EQ(id.index, 1);
  EXPECT_EQ(id.count, 4);
  EXPECT_EQ(PartitionText(id), "1/4");
  for (const char* bad : {"4/4", "x", "1/0", "-1/2", "1/2x", "/2", "1/"}) {
    try {
      ParsePartition(bad, "--partition");
      FAIL() << bad;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("--partition"), std::string::npos) << e.what();
    }
  }
}

TEST(Assignment, OnePartitionGivesGroupGToWalkerGModW) {
  const std::vector<int> groups(7, 0);
  const auto a = AssignGroups(groups, 1, {"a", "b", "c"});
  EXPECT_EQ(a.at("a"), (std::vector<int>{0, 3, 6}));
  EXPECT_EQ(a.at("b"), (std::vector<int>{1, 4}));
  EXPECT_EQ(a.at("c"), (std::vector<int>{2, 5}));
}

TEST(Assignment, WithAsManyWalkersAsPartitionsEachWalkerServesOnePartition) {
  // Groups 0-3 stand in partition 0, 4-7 in partition 1.
  const std::vector<int> groups = {0, 0, 0, 0, 1, 1, 1, 1};
  const auto a = AssignGroups(groups, 2, {"w0", "w1", "w2", "w3"});
  EXPECT_EQ(a.at("w0"), (std::vector<int>{0, 2}));
  EXPECT_EQ(a.at("w2"), (std::vector<int>{1, 3}));
  EXPECT_EQ(a.at("w1"), (std::vector<int>{4, 6}));
  EXPECT_EQ(a.at("w3"), (std::vector<int>{5, 7}));
}

TEST(Assignment, WithFewerWalkersThanPartitionsEveryPartitionHasOneWalker) {
  const std::vector<int> groups = {0, 1, 2, 3, 0, 1, 2, 3};
  const auto a = AssignGroups(groups, 4, {"w0", "w1"});
  EXPECT_EQ(a.at("w0"), (std::vector<int>{0, 2, 4, 6}));  // partitions 0 and 2
  EXPECT_EQ(a.at("w1"), (std::vector<int>{1, 3, 5, 7}));  // partitions 1 and 3
  EXPECT_TRUE(AssignGroups(groups, 4, {}).empty());
}

// Partition 1 publishes version 1 while partition 0 still collects step 0:
// the replica keeps the table of version 0 (what step 0's updates are
// computed from) until partition 0's version 1 is in too.
TEST(TableReplica, PartitionedLockstepReplicaHoldsOneWholeVersionAtATime) {
  const RunSpec spec = PartitionedGG1(2);
  const PartitionMap map(spec);
  ProbabilityTable table(*spec.game);
  TableReplica replica(spec);
  for (std::uint32_t s = 0; s < NumShards(spec); ++s) replica.apply(MakeShard(spec, table, s, 0, 0));
  ASSERT_TRUE(replica.at_version(0));

  const auto a0 = static_cast<AutomatonId>(map.automata(0).first);
  const auto a1 = static_cast<AutomatonId>(map.automata(1).first);
  const std::vector<double> before0(table.probabilities(a0).begin(), table.probabilities(a0).end());
  const std::vector<double> before1(table.probabilities(a1).begin(), table.probabilities(a1).end());
  const LinearScheme scheme = spec.params().scheme;
  table.update(a0, 0, 0.9, scheme);
  table.update(a1, 0, 0.9, scheme);
  const ShardSpan second = map.shards(1);
  for (std::uint32_t s = second.first; s < second.end; ++s) replica.apply(MakeShard(spec, table, s, 1, 1));
  EXPECT_TRUE(replica.at_version(0));
  EXPECT_EQ(std::vector<double>(replica.table().probabilities(a1).begin(), replica.table().probabilities(a1).end()),
            before1);

  const ShardSpan first = map.shards(0);
  for (std::uint32_t s = first.first; s < first.end; ++s) replica.apply(MakeShard(spec, table, s, 1, 1));
  EXPECT_TRUE(replica.at_version(1));
  EXPECT_NE(std::vector<double>(replica.table().probabilities(a0).begin(), replica.table().probabilities(a0).end()),
            before0);
  EXPECT_NE(std::vector<double>(replica.table().probabilities(a1).begin(), replica.table().probabilities(a1).end()),
            before1);
}

wire::ReinforcementBatch BatchOf(const RunSpec& spec, int partition, std::uint32_t automaton) {
  wire::ReinforcementBatch b;
  b.run_id(spec.run_id);
  b.game_hash(spec.game_hash);
  b.partition(static_cast<std::uint32_t>(partition));
  wire::Reinforcement r;
  r.automaton(automaton);
  r.action(0);
  r.beta(0.5);
  b.reinforcements().push_back(r);
  return b;
}

TEST(StoreChecks, APartitionRefusesBatchesOfAnotherPartitionAndAutomataItDoesNotOwn) {
  const RunSpec spec = PartitionedGG1(2, RunMode::kAsync);
  const PartitionMap map(spec);
  const StoreSeat seat = SeatOf(spec, 1);
  ProbabilityTable table(*spec.game);
  StoreCounters counters;
  std::vector<std::uint8_t> changed(NumShards(spec), 0);
  const std::uint32_t theirs = map.automata(0).first;
  const std::uint32_t mine = map.automata(1).first;
  EXPECT_EQ(ApplyBatch(spec, seat, BatchOf(spec, 0, mine), table, counters, changed), 0u);
  EXPECT_EQ(counters.wrong_partition, 1u);
  EXPECT_EQ(ApplyBatch(spec, seat, BatchOf(spec, 1, theirs), table, counters, changed), 0u);
  EXPECT_EQ(counters.not_owned, 1u);
  EXPECT_EQ(ApplyBatch(spec, seat, BatchOf(spec, 1, mine), table, counters, changed), 1u);
  EXPECT_EQ(counters.rejected(), 2u);
  EXPECT_EQ(changed[map.shards(1).first], 1);
}

// Partition `partition` of `spec`'s first checkpoint (a fresh run's, written
// when its GameSpec arrives).
proto::StoreCheckpoint FirstCheckpoint(const RunSpec& spec, int partition) {
  StoreConfig config;
  config.partition = partition;
  config.partitions = spec.partitions;
  config.checkpoint = true;
  StoreMachine store(config);
  const Payload game_spec(ToGameSpec(spec));
  Outbox out;
  store.on_input(Time(0), Delivery{&game_spec, 1}, out);
  for (const Effect& e : out.effects) {
    if (const auto* write = std::get_if<CheckpointWrite>(&e)) return write->checkpoint;
  }
  ADD_FAILURE() << "no checkpoint";
  return {};
}

// What a store resumed from `checkpoint` says when the GameSpec arrives ("" when it starts).
std::string ResumeRefusalOf(const RunSpec& spec, int partition, const proto::StoreCheckpoint& checkpoint) {
  StoreConfig config;
  config.partition = partition;
  config.partitions = spec.partitions;
  config.checkpoint = true;
  config.resume = Resumed{checkpoint};
  StoreMachine store(config);
  const Payload game_spec(ToGameSpec(spec));
  Outbox out;
  try {
    store.on_input(Time(0), Delivery{&game_spec, 1}, out);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(StorePartition, RefusesACheckpointWhosePendingUpdateIsOutsideItsAutomata) {
  const RunSpec spec = PartitionedGG1(2);
  const PartitionMap map(spec);
  const ProbabilityTable table(*spec.game);
  const proto::StoreCheckpoint fresh = FirstCheckpoint(spec, 1);
  ASSERT_EQ(ResumeRefusalOf(spec, 1, fresh), "");
  const auto with_pending = [&](std::uint32_t automaton, std::uint32_t action, std::uint64_t step) {
    proto::StoreCheckpoint c = fresh;
    proto::PendingStep& p = *c.mutable_pending();
    p.set_step(step);
    p.set_old_state(static_cast<std::int32_t>(spec.game->start_state()));
    p.set_dummies_act(true);
    p.add_automata(automaton);
    p.add_actions(action);
    p.add_betas(0.5);
    return c;
  };
  const std::uint32_t mine = map.automata(1).first;
  const auto expect_refused = [&](const proto::StoreCheckpoint& c, const std::string& phrase) {
    const std::string why = ResumeRefusalOf(spec, 1, c);
    EXPECT_NE(why.find("checkpoint: pending step"), std::string::npos) << why;
    EXPECT_NE(why.find(phrase), std::string::npos) << why;
    EXPECT_NE(why.find("refusing to start over it"), std::string::npos) << why;
  };
  expect_refused(with_pending(static_cast<std::uint32_t>(table.num_automata()) + 1000, 0, 0),
                 "not one of partition 1/2's automata");
  expect_refused(with_pending(map.automata(0).first, 0, 0), "not one of partition 1/2's automata");
  expect_refused(with_pending(mine, 7, 0), "with action 7 of its " + std::to_string(table.num_actions(mine)));
  expect_refused(with_pending(mine, 0, 3), "is not the checkpoint's step 0");
  proto::StoreCheckpoint bad_beta = with_pending(mine, 0, 0);
  bad_beta.mutable_pending()->set_betas(0, 1.5);
  expect_refused(bad_beta, "beta outside [0, 1]");
  proto::StoreCheckpoint terminal = with_pending(mine, 0, 0);
  for (StateId s = 0; s < spec.game->num_states(); ++s) {
    if (spec.game->is_terminal(s)) terminal.mutable_pending()->set_old_state(static_cast<std::int32_t>(s));
  }
  expect_refused(terminal, "is a terminal state");
  // In range and its own, but not every update of its step: refused too, not a crash.
  expect_refused(with_pending(mine, 0, 0), "updates partition 1/2 applies in that step");
}

// A restarted referee continues from partition 0's checkpoint of a run over
// as many partitions as its own, and from nothing else.
// The store's side of the referee's check below: partition 0 of a lockstep run
// refuses a file of its own that holds no run position instead of rebuilding a
// wrong one from it.
TEST(StorePartition, PartitionZeroRefusesItsCheckpointWithoutARunPosition) {
  const RunSpec spec = PartitionedGG1(2);
  const proto::StoreCheckpoint fresh = FirstCheckpoint(spec, 0);
  ASSERT_EQ(ResumeRefusalOf(spec, 0, fresh), "");
  proto::StoreCheckpoint unfollowed = fresh;
  unfollowed.set_old_state(-1);
  const std::string why = ResumeRefusalOf(spec, 0, unfollowed);
  EXPECT_NE(why.find("it holds no run position"), std::string::npos) << why;
  // Partition 1 never follows the position: the same field is no reason to refuse its file.
  proto::StoreCheckpoint other = FirstCheckpoint(spec, 1);
  other.set_old_state(-1);
  EXPECT_EQ(ResumeRefusalOf(spec, 1, other), "");
}

TEST(StorePartition, ARefereeResumesOnlyFromPartitionZerosCheckpointOfItsPartitionCount) {
  const RunSpec spec = PartitionedGG1(2);
  EXPECT_EQ(ResumeRefusal(FirstCheckpoint(spec, 0), spec), "");
  EXPECT_EQ(ResumeRefusal(FirstCheckpoint(spec, 1), spec),
            "it is store partition 1/2's; the run position is in partition 0's");
  EXPECT_EQ(ResumeRefusal(FirstCheckpoint(spec, 0), PartitionedGG1(3)),
            "it is of a run over 2 store partition(s), not 3");
  proto::StoreCheckpoint unfollowed = FirstCheckpoint(spec, 0);
  unfollowed.set_old_state(-1);
  unfollowed.set_step(40);
  EXPECT_EQ(ResumeRefusal(unfollowed, spec),
            "it holds no run position (written by a store partition that did not follow it)");
  const RunSpec single = PartitionedGG1(1);
  EXPECT_EQ(ResumeRefusal(FirstCheckpoint(single, 0), single), "");
}

// Plays `position` (partition 0's, over `spec`'s partitions) until `episodes`
// episodes finished: every agent takes action 0.
void PlayEpisodes(const RunSpec& spec, RunPosition& position, std::size_t episodes) {
  DummyLayout layout(spec);
  const ProbabilityTable table(*spec.game);  // partition 0's: the others' automata as they started
  const std::vector<int> joint(spec.game->num_agents(), 0);
  while (position.finished().size() < episodes) {
    proto::StoreCheckpoint at;
    position.fill(at);
    wire::Tick tick = TickOf(spec, at.step(), at.old_state());
    tick.episode(static_cast<std::uint32_t>(at.episode()));
    tick.episode_step(static_cast<std::uint32_t>(at.episode_step()));
    const ActorMove move = RealTransition(spec, at.step(), at.old_state(), joint);
    position.on_applied(tick, ToTransition(spec, at.episode(), at.step(), move), layout, table);
  }
}

wire::EpisodeReport ReportOf(const RunSpec& spec, std::uint32_t episode, double start_entropy, double general_entropy) {
  wire::EpisodeReport report;
  report.run_id(spec.run_id);
  report.episode(episode);
  report.start_entropy(start_entropy);
  report.general_entropy(general_entropy);
  return report;
}

TEST(RunPosition, PartitionZeroKeepsAFinishedEpisodeOutOfTheLogUntilTheRefereesReportBringsItsEntropies) {
  RunConfig config;
  config.algorithm = "proposed";
  config.max_steps = 3;
  config.episodes = 10;
  const RunSpec spec = MakeRunSpec(LoadGame("gg1"), config, /*seed=*/1, RunMode::kLockstep, /*run_id=*/9, 2);
  RunPosition position(spec);
  PlayEpisodes(spec, position, 1);
  proto::StoreCheckpoint c;
  position.fill(c);
  EXPECT_EQ(position.complete(), 0u) << "finished, but its entropies are of partition 0's automata only";
  EXPECT_FALSE(position.all_complete());
  EXPECT_EQ(c.episodes_in_log(), 0u);

  position.take_report(ReportOf(spec, 0, 0.25, 0.75));
  ASSERT_TRUE(position.all_complete());
  EXPECT_EQ(position.finished()[0].start_entropy(), 0.25);
  EXPECT_EQ(position.finished()[0].general_entropy(), 0.75);
  position.fill(c);
  EXPECT_EQ(c.episodes_in_log(), 1u);

  // A report repeated (a restarted referee sends its history again) changes nothing.
  position.take_report(ReportOf(spec, 0, 0.5, 0.5));
  EXPECT_EQ(position.finished()[0].start_entropy(), 0.25);

  // A restarted partition 0 may read reports before it finishes their
  // episodes, in any order: each completes its episode once finished.
  position.take_report(ReportOf(spec, 2, 0.125, 0.375));
  position.take_report(ReportOf(spec, 1, 0.0625, 0.1875));
  PlayEpisodes(spec, position, 2);
  EXPECT_EQ(position.complete(), 2u);
  EXPECT_EQ(position.finished()[1].general_entropy(), 0.1875);
  PlayEpisodes(spec, position, 4);
  EXPECT_EQ(position.complete(), 3u) << "episode 3 waits for its report";
  EXPECT_EQ(position.finished()[2].start_entropy(), 0.125);
}

TEST(RunPosition, TheSingleStoreTakesItsEntropiesFromItsOwnTableAndIgnoresReports) {
  RunConfig config;
  config.algorithm = "proposed";
  config.max_steps = 3;
  const RunSpec spec = MakeRunSpec(LoadGame("gg1"), config, /*seed=*/1, RunMode::kLockstep, /*run_id=*/9, 1);
  RunPosition position(spec);
  PlayEpisodes(spec, position, 1);
  EXPECT_TRUE(position.all_complete());
  const double general = position.finished()[0].general_entropy();
  position.take_report(ReportOf(spec, 0, 0.25, 0.75));
  EXPECT_EQ(position.finished()[0].general_entropy(), general);
}

// A pending step's Transition survives the checkpoint unchanged.
TEST(RunPosition, APendingStepKeepsItsTickAndTransition) {
  const RunSpec spec = PartitionedGG1(2);
  const std::vector<int> joint(spec.game->num_agents(), 1);
  const StateId start = spec.game->start_state();
  const wire::Transition sent = ToTransition(spec, 4, 17, RealTransition(spec, 17, start, joint));
  proto::PendingStep p;
  p.set_step(17);
  p.set_episode(4);
  p.set_episode_step(2);
  p.set_old_state(start);
  p.set_dummies_act(true);
  KeepTransition(sent, p);
  EXPECT_EQ(PendingTransition(spec.run_id, p), sent);
  const wire::Tick tick = PendingTick(spec.run_id, p);
  EXPECT_EQ(tick.step(), 17u);
  EXPECT_EQ(tick.episode_step(), 2u);
  EXPECT_EQ(tick.old_state(), start);
  EXPECT_TRUE(tick.dummies_act());
}

}  // namespace
}  // namespace lamas::protocol
