#include "common/protocol/partition_map.hpp"

#include <algorithm>

#include "common/core/error.hpp"
#include "common/protocol/run_spec.hpp"
#include "common/protocol/shard_view.hpp"

namespace lamas::protocol {

std::uint32_t PartitionedShardSize(std::uint32_t total_automata, int num_agents, int partitions,
                                   int max_actions) {
  const std::uint32_t widest = ShardSizeFor(max_actions);
  if (partitions <= 1) return widest;
  const auto agents = static_cast<std::uint32_t>(std::max(1, num_agents));
  const auto k = static_cast<std::uint32_t>(partitions);
  std::uint32_t size = std::min(widest, (total_automata + k - 1) / k);
  size = std::max(agents, size / agents * agents);
  if (ShardCount(total_automata, size) < k) {
    throw UsageError("--stores " + std::to_string(partitions) + ": the game has " + std::to_string(total_automata / agents) +
                     " non-terminal states, too few to give each of " + std::to_string(partitions) +
                     " store partitions one");
  }
  return size;
}

PartitionMap::PartitionMap(const RunSpec& spec) : PartitionMap(spec.total_automata, spec.shard_size, spec.partitions) {}

PartitionMap::PartitionMap(std::uint32_t total_automata, std::uint32_t shard_size, int partitions)
    : total_(total_automata), shard_size_(shard_size), partitions_(partitions) {
  const std::uint32_t shards = ShardCount(total_automata, shard_size);
  LAMAS_CHECK(partitions >= 1 && static_cast<std::uint32_t>(partitions) <= shards,
              "every partition owns at least one shard");
  first_shard_.resize(partitions + 1);
  for (int p = 0; p <= partitions; ++p) {
    first_shard_[p] = static_cast<std::uint32_t>(static_cast<std::uint64_t>(p) * shards / partitions);
  }
  owner_.resize(shards);
  for (int p = 0; p < partitions; ++p) {
    std::fill(owner_.begin() + first_shard_[p], owner_.begin() + first_shard_[p + 1], p);
  }
}

AutomatonRange PartitionMap::automata(int partition) const {
  const ShardSpan s = shards(partition);
  return {s.first * shard_size_, std::min(total_, s.end * shard_size_)};
}

PartitionId ParsePartition(const std::string& text, const std::string& flag) {
  const auto slash = text.find('/');
  PartitionId id;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    id.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("index");
    const std::string count = text.substr(slash + 1);
    id.count = std::stoi(count, &used);
    if (used != count.size()) throw std::invalid_argument("count");
  } catch (const std::exception&) {
    throw UsageError(flag + " must be i/K (partition i of K, from 0); got '" + text + "'");
  }
  if (id.count < 1 || id.count > kMaxPartitions || id.index < 0 || id.index >= id.count) {
    throw UsageError(flag + " " + text + ": need 0 <= i < K <= " + std::to_string(kMaxPartitions));
  }
  return id;
}

std::string PartitionText(PartitionId id) { return std::to_string(id.index) + "/" + std::to_string(id.count); }

}  // namespace lamas::protocol
