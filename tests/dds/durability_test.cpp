// Durable topics (GameSpec, shards, walker assignments) reach a reader that
// joins after the samples were written, keeping the newest one per instance.
#include <gtest/gtest.h>

#include <map>

#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "tests/dds/collect.hpp"
#include "tests/dds/support.hpp"
#include "tests/dds/wire_samples.hpp"

namespace lamas::dds {
namespace {

using testing::Collect;

TEST(Durability, ALateReaderReceivesTheGameSpecWrittenBeforeItExisted) {
  Participant referee(testing::ProcessDomain());
  Topic<wire::GameSpec> referee_topic(referee);
  Writer<wire::GameSpec> writer(referee_topic);
  ASSERT_TRUE(writer.write(testing::MakeGameSpec(/*run_id=*/6)));
  ASSERT_TRUE(writer.write(testing::MakeGameSpec(/*run_id=*/7)));  // keep-last 1: only this one

  Participant walker(testing::ProcessDomain());
  Topic<wire::GameSpec> walker_topic(walker);
  Reader<wire::GameSpec> reader(walker_topic);
  const auto got = Collect(reader, [](const auto& g) { return !g.empty(); });

  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], testing::MakeGameSpec(7));  // 200 kB definition intact
}

TEST(Durability, ALateReaderReceivesTheNewestVersionOfEveryShard) {
  constexpr std::uint32_t kShards = 20;
  Participant store(testing::ProcessDomain());
  Topic<wire::AutomatonShard> store_topic(store);
  Writer<wire::AutomatonShard> writer(store_topic);
  for (std::uint64_t version : {1u, 2u}) {
    for (std::uint32_t s = 0; s < kShards; ++s) {
      ASSERT_TRUE(writer.write(testing::MakeShard(s, version)));
    }
  }

  Participant walker(testing::ProcessDomain());
  Topic<wire::AutomatonShard> walker_topic(walker);
  Reader<wire::AutomatonShard> reader(walker_topic);
  const auto got = Collect(reader, [](const auto& g) { return g.size() >= kShards; });
  // Anything still in flight would arrive within this grace wait.
  const auto late = Collect(reader, [](const auto&) { return false; }, std::chrono::milliseconds(300));

  ASSERT_EQ(got.size(), kShards);
  EXPECT_TRUE(late.empty());
  std::map<std::uint32_t, std::uint64_t> versions;
  for (const auto& shard : got) versions[shard.shard()] = shard.version();
  ASSERT_EQ(versions.size(), kShards);
  for (const auto& [shard, version] : versions) EXPECT_EQ(version, 2u) << "shard " << shard;
}

TEST(Durability, ALateWalkerReceivesItsAssignmentAmongMany) {
  Participant assigner(testing::ProcessDomain());
  Topic<wire::WalkerAssignment> assigner_topic(assigner);
  Writer<wire::WalkerAssignment> writer(assigner_topic);
  constexpr int kWalkers = 16;
  for (int w = 0; w < kWalkers; ++w) {
    wire::WalkerAssignment assignment;
    assignment.walker("walker-" + std::to_string(w));
    assignment.epoch(1);
    assignment.dummy_states({w, w + kWalkers});
    ASSERT_TRUE(writer.write(assignment));
  }

  Participant walker(testing::ProcessDomain());
  Topic<wire::WalkerAssignment> walker_topic(walker);
  Reader<wire::WalkerAssignment> reader(walker_topic);
  const auto got = Collect(reader, [](const auto& g) { return g.size() >= kWalkers; });

  ASSERT_EQ(got.size(), static_cast<std::size_t>(kWalkers));
  for (const auto& assignment : got) {
    const int w = std::stoi(assignment.walker().to_string().substr(7));
    EXPECT_EQ(assignment.dummy_states(), (std::vector<std::int32_t>{w, w + kWalkers}));
  }
}

}  // namespace
}  // namespace lamas::dds
