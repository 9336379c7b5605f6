// File: shard_view.hpp
// The layout of the automata table on the wire (idl/lamas_wire.idl,
// AutomatonShard): the table of `total` automata is cut into shards of
// `shard_size` consecutive automata (the last may be shorter); shard s holds
// automata [s * shard_size, min(total, (s + 1) * shard_size)). Inside a shard,
// num_actions[k] gives automaton k's action count and the probabilities are
// concatenated in automaton order. ShardView checks a received shard and
// gives each automaton's probabilities without copying.
//
//   const lamas::protocol::ShardView view(shard);          // throws UsageError if malformed
//   std::span<const double> p = view.probabilities(view.first() + 3);
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "lamas_wire.h"

namespace lamas::protocol {

struct ShardRange {
  std::uint32_t first = 0;
  std::uint32_t count = 0;
};

std::uint32_t ShardCount(std::uint32_t total, std::uint32_t shard_size);
// What every shard of a table of `automata` automata and `probabilities`
// probabilities carries, headers aside: an action count (octet) per automaton
// and a double per probability. A publication of the whole table sends this
// to each reader at once (common/dds/socket_buffers.hpp).
inline std::uint64_t ShardPayloadBytes(std::uint64_t automata, std::uint64_t probabilities) {
  return automata + 8 * probabilities;
}
// A shard is one sample, and it holds as many automata as fit one UDP
// datagram: Fast DDS 2.9.1 sends a sample of up to 65,500 bytes, headers
// included, in one datagram and a larger one in fragments of a datagram each,
// and a whole-table publication costs the store mostly per datagram and
// reader (docs/dds-figures.md, "Shards that fill a datagram"). This is the
// share of the datagram for a sample's array (the automata, ShardPayloadBytes;
// a batch's reinforcements); the sample's other fields (at most 200 bytes)
// and the RTPS headers fit in the rest.
inline constexpr std::uint64_t kDatagramBudgetBytes = 62'000;
// An async walker's batch fills a datagram too, since the store pays mostly
// per sample received: a Reinforcement is 16 bytes of CDR (the automaton, the
// action, 3 bytes of padding, beta), so 3,875 of them.
inline constexpr std::uint64_t kReinforcementWireBytes = 16;
inline constexpr int kWalkerBatchSize =
    static_cast<int>(kDatagramBudgetBytes / kReinforcementWireBytes);
// Automata per shard of a table whose widest automaton has `max_actions`
// actions (>= 1): 1,878 for four actions.
std::uint32_t ShardSizeFor(int max_actions);
// The automata of shard `shard`; requires shard < ShardCount(total, shard_size).
ShardRange RangeOfShard(std::uint32_t shard, std::uint32_t total, std::uint32_t shard_size);

class ShardView {
 public:
  // Checks count == num_actions.size() >= 1, every num_actions >= 1, and
  // probabilities.size() == sum(num_actions); throws UsageError naming the shard.
  explicit ShardView(const wire::AutomatonShard& shard);

  std::uint32_t first() const { return first_; }
  std::uint32_t count() const { return count_; }
  bool holds(std::uint32_t automaton) const {
    return automaton >= first() && automaton - first() < count();
  }
  // `automaton` is the table-wide index; requires holds(automaton).
  std::span<const double> probabilities(std::uint32_t automaton) const;

 private:
  const wire::AutomatonShard* shard_;
  std::uint32_t first_;  // the shard's fields, read once (the generated accessors are out of line)
  std::uint32_t count_;
  const double* values_;
  std::vector<std::uint32_t> offsets_;  // count + 1 entries
};

}  // namespace lamas::protocol
