// Keyed topics carry more instances than Fast DDS's default limit of 10, and
// the wire types survive the round trip, between two participants in one
// process.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "tests/dds/collect.hpp"
#include "tests/dds/support.hpp"
#include "tests/dds/wire_samples.hpp"

namespace lamas::dds {
namespace {

using testing::Collect;
using testing::MakeShard;

constexpr std::uint32_t kShards = 50;  // > the default max_instances of 10

std::set<std::uint32_t> ShardIds(const std::vector<wire::AutomatonShard>& shards) {
  std::set<std::uint32_t> ids;
  for (const auto& shard : shards) ids.insert(shard.shard());
  return ids;
}

TEST(KeyedTopics, TwoParticipantsExchangeFiftyShardInstancesWithTheirProbabilities) {
  Participant writer_side(testing::ProcessDomain());
  Participant reader_side(testing::ProcessDomain());
  Topic<wire::AutomatonShard> writer_topic(writer_side);
  Topic<wire::AutomatonShard> reader_topic(reader_side);
  Writer<wire::AutomatonShard> writer(writer_topic);
  Reader<wire::AutomatonShard> reader(reader_topic);
  ASSERT_TRUE(writer.wait_for_readers(1, testing::kDeadline));

  for (std::uint32_t s = 0; s < kShards; ++s) ASSERT_TRUE(writer.write(MakeShard(s, 1)));
  const auto got = Collect(reader, [](const auto& g) { return ShardIds(g).size() >= kShards; });

  ASSERT_EQ(ShardIds(got).size(), kShards);
  for (const auto& shard : got) {
    const protocol::ShardView view(shard);
    EXPECT_EQ(view.first(), shard.shard() * testing::kTestShardSize);
    EXPECT_EQ(view.probabilities(view.first() + 7)[0],
              testing::ExpectedFirstProbability(shard.shard(), 1));
  }
}

// The pitfall the QoS table exists for: the same exchange into a reader left
// at Fast DDS's default resource limits stops at 10 instances.
TEST(KeyedTopics, AReaderWithDefaultResourceLimitsStopsAtTenInstances) {
  Participant writer_side(testing::ProcessDomain());
  Participant reader_side(testing::ProcessDomain());
  Topic<wire::AutomatonShard> writer_topic(writer_side);
  Topic<wire::AutomatonShard> reader_topic(reader_side);
  Writer<wire::AutomatonShard> writer(writer_topic);
  Reader<wire::AutomatonShard> ours(reader_topic);
  TopicPolicy capped = PolicyFor(TopicKind::kShard);
  capped.max_instances = 10;  // Fast DDS 2.9.1's default
  Reader<wire::AutomatonShard> defaulted(reader_topic, capped);
  ASSERT_TRUE(writer.wait_for_readers(2, testing::kDeadline));

  for (std::uint32_t s = 0; s < kShards; ++s) ASSERT_TRUE(writer.write(MakeShard(s, 1)));
  const auto all = Collect(ours, [](const auto& g) { return ShardIds(g).size() >= kShards; });
  const auto capped_got = Collect(defaulted, [](const auto& g) { return ShardIds(g).size() >= 10; });

  EXPECT_EQ(ShardIds(all).size(), kShards);
  EXPECT_EQ(ShardIds(capped_got).size(), 10u);
}

wire::ReinforcementBatch Batch(const std::string& source, std::uint64_t number) {
  wire::ReinforcementBatch batch;
  batch.source(source);
  batch.batch(number);
  batch.reinforcements().resize(3);
  batch.reinforcements()[1].automaton(7);
  batch.reinforcements()[1].action(2);
  batch.reinforcements()[1].beta(0.25);
  return batch;
}

// The store's view: twelve sources (one writer each, as every walker and agent
// has), each source's batches complete and in order.
TEST(KeyedTopics, BatchesFromTwelveSourcesArriveCompleteAndInOrderPerSource) {
  constexpr int kSources = 12, kBatches = 5;
  Participant participant(testing::ProcessDomain());
  Topic<wire::ReinforcementBatch> topic(participant);
  Reader<wire::ReinforcementBatch> reader(topic);
  std::vector<Writer<wire::ReinforcementBatch>> writers;
  for (int s = 0; s < kSources; ++s) writers.emplace_back(topic);
  for (auto& writer : writers) ASSERT_TRUE(writer.wait_for_readers(1, testing::kDeadline));

  for (int b = 0; b < kBatches; ++b) {
    for (int s = 0; s < kSources; ++s) {
      ASSERT_TRUE(writers[s].write(Batch("walker-" + std::to_string(s), b)));
    }
  }
  const auto got = Collect(reader, [](const auto& g) { return g.size() >= kSources * kBatches; });

  ASSERT_EQ(got.size(), static_cast<std::size_t>(kSources * kBatches));
  std::map<std::string, std::uint64_t> next;
  for (const auto& batch : got) {
    EXPECT_EQ(batch.batch(), next[batch.source().to_string()]++) << batch.source().to_string();
    EXPECT_EQ(batch.reinforcements(), Batch("", 0).reinforcements());
  }
  EXPECT_EQ(next.size(), static_cast<std::size_t>(kSources));
}

// qos.hpp: a reinforcement writer's history holds one source, which is what
// makes small batches fast; a second source on the same writer is refused.
TEST(KeyedTopics, AReinforcementWriterRefusesASecondSource) {
  Participant participant(testing::ProcessDomain());
  Topic<wire::ReinforcementBatch> topic(participant);
  Writer<wire::ReinforcementBatch> writer(topic);
  EXPECT_TRUE(writer.write(Batch("walker-1", 0)));
  EXPECT_FALSE(writer.write(Batch("walker-2", 0)));
  EXPECT_TRUE(writer.write(Batch("walker-1", 1)));
}

}  // namespace
}  // namespace lamas::dds
