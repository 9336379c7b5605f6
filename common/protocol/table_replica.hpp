// File: table_replica.hpp
// The probability table on the wire (idl/lamas_wire.idl, AutomatonShard): the
// store cuts its table into shards (MakeShard); every other process keeps a
// TableReplica that the shards it receives overwrite. A replica is "at version
// v" when every shard it holds carries version v: in lockstep the store
// republishes every shard after each step with version = the number of steps
// applied, so at_version(t) means "the table as it was at the start of step t"
// (design S5). Shards of another run or game, or malformed ones, are refused
// (counted), never applied: wire data never trips a contract check. In a
// lockstep run over several store partitions the replica moves from one
// version to the next only when every shard of the next is in.
//
//   TableReplica replica(spec);
//   for (const auto& shard : shards.take()) replica.apply(shard);
//   if (replica.at_version(tick.step())) Answer(tick, replica.table());
#pragma once

#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/algorithms/la_step.hpp"
#include "common/automata/probability_table.hpp"
#include "common/protocol/run_spec.hpp"
#include "common/protocol/shard_view.hpp"
#include "lamas_wire.h"

namespace lamas::protocol {

// The version of the table an async store publishes once the run is over.
inline constexpr std::uint64_t kFinalVersion = std::numeric_limits<std::uint64_t>::max();

std::uint32_t NumShards(const RunSpec& spec);

// Shard `shard` of `table`, stamped with the run, `version` and `agent_steps`
// (lockstep: the version).
wire::AutomatonShard MakeShard(const RunSpec& spec, const ProbabilityTable& table,
                               std::uint32_t shard, std::uint64_t version, std::uint64_t agent_steps);

class TableReplica {
 public:
  explicit TableReplica(const RunSpec& spec);

  // True when applied; false when refused (another run or game, a layout that
  // disagrees with the game, or values that are not probability vectors).
  bool apply(const wire::AutomatonShard& shard);

  bool complete() const { return missing_ == 0; }
  bool at_version(std::uint64_t version) const;
  // The lowest version held (0 while incomplete).
  std::uint64_t min_version() const;
  // The highest agent_steps of any shard held: async agents act on a table
  // that holds their own updates up to a bound (real_agent.hpp).
  std::uint64_t agent_steps() const { return agent_steps_; }
  // Async agents: the agent's own update of `step`, applied to this table now
  // and again over every newer shard of its automaton that does not hold it
  // yet (the shard's agent_next_steps entry of `agent` at most `step`), until
  // one does. So the table an agent reads holds all its own updates however
  // far the store's shards lag: it need not wait for the store to act on
  // them (agent_machine.cpp). At most kMaxOwnUpdates wait (the oldest go first:
  // one that long unpublished is one a restarted store lost). The store may
  // have applied walkers' updates of the automaton before the agent's, so the
  // agent's table is not one the store held: async's tables never are.
  void apply_own(int agent, std::uint64_t step, const PendingUpdate& update);
  std::size_t own_waiting() const { return own_.size(); }
  static constexpr std::size_t kMaxOwnUpdates = 64;

  // "at version V" or "incomplete", for the logs of a waiting process.
  std::string describe() const;
  std::uint64_t refused() const { return refused_; }
  const ProbabilityTable& table() const { return table_; }

 private:
  bool valid(const wire::AutomatonShard& shard, const ShardView& view) const;
  void write(const ShardView& view, const wire::AutomatonShard& shard);
  // Staging: applies the staged shards once every shard has a newer version.
  void advance();
  // The own updates of automata [first, end) that the shards just written do
  // not hold, applied again in step order; the rest are dropped.
  void reapply_own(std::uint32_t first, std::uint32_t end);

  struct OwnUpdate {
    int agent;
    std::uint64_t step;
    PendingUpdate update;
  };

  const RunSpec* spec_;
  ProbabilityTable table_;
  std::vector<std::uint64_t> versions_;
  std::vector<std::uint8_t> received_;
  std::uint32_t missing_;
  std::uint64_t refused_ = 0;
  std::uint64_t agent_steps_ = 0;
  std::vector<std::uint64_t> agent_next_;  // per shard and agent: AutomatonShard.agent_next_steps
  std::deque<OwnUpdate> own_;              // in step order
  // Lockstep with several store partitions: each publishes its shards of
  // version t + 1 once its own part of step t is applied, while another may
  // still wait for step t's updates, computed from version t. A shard newer
  // than the rest waits here, so the table is only ever one whole version.
  bool staging_;
  std::vector<std::optional<wire::AutomatonShard>> staged_;
};

}  // namespace lamas::protocol
