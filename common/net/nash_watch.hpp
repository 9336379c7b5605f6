// File: nash_watch.hpp
// Whether a networked run's greedy policy follows a Nash path (design S10,
// common/eval/nash_path.hpp), as `lamas monitor` sees it: the game arrives in
// the GameSpec, the table in the store's AutomatonShards (a TableReplica), and
// the verdict is recomputed only when the replica holds a newer table.
//
//   NashWatch watch(spec_sample);           // throws UsageError for a game this build cannot read
//   watch.on_shard(shard);
//   if (auto v = watch.verdict()) std::cout << (v->on_path ? "on a Nash path" : "not yet");
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "common/protocol/run_spec.hpp"
#include "common/protocol/table_replica.hpp"
#include "lamas_wire.h"

namespace lamas::net {

class NashWatch {
 public:
  explicit NashWatch(const wire::GameSpec& spec);

  void on_shard(const wire::AutomatonShard& shard);

  struct Verdict {
    bool on_path = false;
    std::uint64_t version = 0;  // the table version judged
  };
  // nullopt until the replica holds every shard.
  std::optional<Verdict> verdict() const;

 private:
  std::unique_ptr<protocol::RunSpec> spec_;  // the replica keeps a pointer to it
  protocol::TableReplica replica_;
  mutable std::optional<Verdict> verdict_;  // the last one, by table version
};

}  // namespace lamas::net
