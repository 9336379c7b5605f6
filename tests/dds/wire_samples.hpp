// File: wire_samples.hpp
// Deterministic wire samples for the DDS tests: shard s of a table of 4-action
// automata, kTestShardSize automata per shard, every probability derived
// from (shard, version) so a receiver can check it got the right sample.
//
//   wire::AutomatonShard shard = MakeShard(/*shard=*/3, /*version=*/2);
#pragma once

#include <cstdint>

#include "common/protocol/shard_view.hpp"

namespace lamas::dds::testing {

inline constexpr std::uint32_t kTestActions = 4;
// What a run of 4-action automata uses.
inline const std::uint32_t kTestShardSize = protocol::ShardSizeFor(kTestActions);

// Automaton k's probabilities are {w, w, w, 1 - 3w} with w = 0.25 / (1 + version + shard).
wire::AutomatonShard MakeShard(std::uint32_t shard, std::uint64_t version);
double ExpectedFirstProbability(std::uint32_t shard, std::uint64_t version);

wire::GameSpec MakeGameSpec(std::uint64_t run_id);

}  // namespace lamas::dds::testing
