// File: partition_map.hpp
// The probability table split by state over K store processes (issue 14):
// the wire shards (shard_view.hpp) are cut so that no state's automata straddle
// two shards, and partition p of K owns the consecutive shards
// [p * S / K, (p + 1) * S / K) of the S shards. So a partition owns whole
// states, its automata are one contiguous range, and any process that knows
// (total automata, shard size, K) from the GameSpec knows every automaton's
// owner. Partition 0 of 1 owns the whole table (the single store).
//
//   const PartitionMap map(spec);                 // spec.partitions from GameSpec
//   const int owner = map.owner(automaton);       // where its reinforcement goes
//   const AutomatonRange mine = map.automata(p);  // what store p applies and publishes
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lamas::protocol {

struct RunSpec;

// The most partitions a run may have (the shard topic's instances bound it too).
inline constexpr int kMaxPartitions = 256;

struct AutomatonRange {
  std::uint32_t first = 0;
  std::uint32_t end = 0;  // one past the last
  bool holds(std::uint32_t automaton) const { return automaton >= first && automaton < end; }
  std::uint32_t size() const { return end - first; }
};

struct ShardSpan {
  std::uint32_t first = 0;
  std::uint32_t end = 0;
};

// The shard size a run of `partitions` partitions uses: ShardSizeFor(max_actions)
// for one partition; otherwise at most that, small enough that every partition
// gets a shard, and a multiple of the agents so shards hold whole states.
std::uint32_t PartitionedShardSize(std::uint32_t total_automata, int num_agents, int partitions,
                                   int max_actions);

class PartitionMap {
 public:
  explicit PartitionMap(const RunSpec& spec);
  PartitionMap(std::uint32_t total_automata, std::uint32_t shard_size, int partitions);

  int partitions() const { return partitions_; }
  int owner_of_shard(std::uint32_t shard) const { return owner_[shard]; }
  int owner(std::uint32_t automaton) const { return owner_[automaton / shard_size_]; }
  ShardSpan shards(int partition) const { return {first_shard_[partition], first_shard_[partition + 1]}; }
  AutomatonRange automata(int partition) const;

 private:
  std::uint32_t total_;
  std::uint32_t shard_size_;
  int partitions_;
  std::vector<std::uint32_t> first_shard_;  // partitions + 1 entries
  std::vector<std::int32_t> owner_;         // per shard
};

// "i/K" -> (i, K), 0 <= i < K <= kMaxPartitions; throws UsageError naming `flag`.
struct PartitionId {
  int index = 0;
  int count = 1;
};
PartitionId ParsePartition(const std::string& text, const std::string& flag);
std::string PartitionText(PartitionId id);  // "i/K"

}  // namespace lamas::protocol
