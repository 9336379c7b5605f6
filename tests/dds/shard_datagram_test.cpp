// A shard is sized to travel in one UDP datagram (common/protocol/shard_view.hpp,
// ShardSizeFor), and so is an async walker's batch (kWalkerBatchSize): Fast
// DDS 2.9.1 sends a sample of up to 65,500 bytes, RTPS headers included, in
// one datagram, and a larger one in fragments.
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <string>

#include "common/protocol/shard_view.hpp"
#include "lamas_wirePubSubTypes.h"

namespace lamas::protocol {
namespace {

constexpr std::uint32_t kDatagramBytes = 65'500;  // Fast DDS's UDPv4 maxMessageSize default
// The RTPS message header, INFO_TS, INFO_DST, the DATA submessage's header, its
// inline QoS (key hash, status) and a piggybacked HEARTBEAT: under 200 bytes.
constexpr std::uint32_t kRtpsHeaderBytes = 300;

// A full shard of `actions`-action automata with every other field at its
// largest: a 64-character game hash and eight agents' progress.
wire::AutomatonShard WidestShard(int actions) {
  const std::uint32_t size = ShardSizeFor(actions);
  wire::AutomatonShard shard;
  shard.shard(1'000'000);
  shard.run_id(~0ULL);
  shard.game_hash(std::string(64, 'f'));
  shard.version(~0ULL);
  shard.agent_steps(~0ULL);
  shard.agent_next_steps(std::vector<std::uint64_t>(8, ~0ULL));
  shard.first_automaton(1'000'000 * size);
  shard.count(size);
  shard.num_actions(std::vector<std::uint8_t>(size, static_cast<std::uint8_t>(actions)));
  shard.probabilities(std::vector<double>(static_cast<std::size_t>(size) * actions, 1.0 / actions));
  return shard;
}

// A full walker batch with every other field at its largest: 64-character
// source and game hash.
wire::ReinforcementBatch WidestBatch() {
  wire::ReinforcementBatch batch;
  batch.source(std::string(64, 'w'));
  batch.role(wire::SOURCE_ROLE_WALKER);
  batch.agent(~0U);
  batch.incarnation(~0ULL);
  batch.run_id(~0ULL);
  batch.game_hash(std::string(64, 'f'));
  batch.step(~0ULL);
  batch.batch(~0ULL);
  batch.partition(~0U);
  wire::Reinforcement r;
  r.automaton(~0U);
  r.action(255);
  r.beta(1.0);
  batch.reinforcements(
      std::vector<wire::Reinforcement>(static_cast<std::size_t>(kWalkerBatchSize), r));
  return batch;
}

template <class PubSubType, class T>
std::uint32_t SerializedBytes(T& sample) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return payload.length;
}

std::uint32_t SerializedBytes(wire::AutomatonShard& shard) {
  return SerializedBytes<wire::AutomatonShardPubSubType>(shard);
}

TEST(ShardSize, AFullShardOfTheWidestAutomataFitsOneDatagramWithItsHeaders) {
  for (const int actions : {1, 2, 4, 5, 9, 16, 255}) {
    wire::AutomatonShard shard = WidestShard(actions);
    EXPECT_LE(SerializedBytes(shard) + kRtpsHeaderBytes, kDatagramBytes) << actions << " actions";
  }
}

TEST(ShardSize, AShardOfFourActionAutomataFillsMostOfItsDatagram) {
  // The grid games' interior automata: a shard half this size doubles the
  // datagrams (and sends) of every whole-table publication.
  wire::AutomatonShard shard = WidestShard(4);
  EXPECT_GE(SerializedBytes(shard), kDatagramBytes * 9 / 10);
  EXPECT_EQ(ShardSizeFor(4), 1878u);
}

TEST(WalkerBatch, AFullWalkerBatchFitsOneDatagramWithItsHeaders) {
  wire::ReinforcementBatch batch = WidestBatch();
  EXPECT_LE(SerializedBytes<wire::ReinforcementBatchPubSubType>(batch) + kRtpsHeaderBytes,
            kDatagramBytes);
}

TEST(WalkerBatch, AFullWalkerBatchFillsMostOfItsDatagram) {
  // The store pays mostly per sample received (docs/dds-figures.md, "Walker
  // batches that fill a datagram"): half this size doubles its samples.
  wire::ReinforcementBatch batch = WidestBatch();
  EXPECT_GE(SerializedBytes<wire::ReinforcementBatchPubSubType>(batch), kDatagramBytes * 9 / 10);
  EXPECT_EQ(kWalkerBatchSize, 3875);
}

}  // namespace
}  // namespace lamas::protocol
