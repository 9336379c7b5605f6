// The AutomatonShard layout: table split, per-automaton spans, and malformed
// shards rejected as UsageError (they come off the wire).
#include <gtest/gtest.h>

#include "common/core/error.hpp"
#include "common/protocol/shard_view.hpp"
#include "tests/dds/wire_samples.hpp"

namespace lamas::protocol {
namespace {

wire::AutomatonShard ThreeAutomata() {
  wire::AutomatonShard shard;
  shard.shard(0);
  shard.first_automaton(10);
  shard.count(3);
  shard.num_actions({2, 4, 3});
  shard.probabilities({0.5, 0.5, 0.1, 0.2, 0.3, 0.4, 0.2, 0.2, 0.6});
  return shard;
}

TEST(ShardLayout, ATableSplitsIntoFullShardsAndOneShorterLastShard) {
  EXPECT_EQ(ShardCount(2500, 1024), 3u);
  EXPECT_EQ(ShardCount(2048, 1024), 2u);
  EXPECT_EQ(RangeOfShard(2, 2500, 1024).first, 2048u);
  EXPECT_EQ(RangeOfShard(2, 2500, 1024).count, 452u);
  EXPECT_EQ(RangeOfShard(1, 2048, 1024).count, 1024u);
}

TEST(ShardView, EachAutomatonSeesItsOwnSliceOfTheProbabilities) {
  const auto shard = ThreeAutomata();
  const ShardView view(shard);
  EXPECT_TRUE(view.holds(12));
  EXPECT_FALSE(view.holds(13));
  EXPECT_FALSE(view.holds(9));
  const auto p = view.probabilities(11);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0], 0.1);
  EXPECT_EQ(p[3], 0.4);
  EXPECT_EQ(view.probabilities(12).size(), 3u);
  EXPECT_EQ(view.probabilities(12)[2], 0.6);
}

TEST(ShardView, AShardWhoseProbabilityCountDisagreesWithItsLayoutIsRejected) {
  auto shard = ThreeAutomata();
  shard.probabilities().pop_back();
  EXPECT_THROW(ShardView{shard}, UsageError);
}

TEST(ShardView, AShardWithACountUnlikeItsNumActionsIsRejected) {
  auto shard = ThreeAutomata();
  shard.count(4);
  EXPECT_THROW(ShardView{shard}, UsageError);
}

TEST(ShardView, AnAutomatonWithNoActionsIsRejected) {
  auto shard = ThreeAutomata();
  shard.num_actions()[1] = 0;
  EXPECT_THROW(ShardView{shard}, UsageError);
}

TEST(ShardView, TheTestShardsAreWellFormed) {
  const auto shard = dds::testing::MakeShard(3, 1);
  const ShardView view(shard);
  EXPECT_EQ(view.first(), 3 * dds::testing::kTestShardSize);
  EXPECT_EQ(view.probabilities(view.first()).size(), dds::testing::kTestActions);
}

}  // namespace
}  // namespace lamas::protocol
