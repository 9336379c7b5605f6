// File: automata_store.hpp
// The automata-store process (design section 2): the single writer of the
// probability table. It learns the run from GameSpec, publishes the table as
// keyed, durable shards, applies the reinforcement batches of agents and
// walkers (store_core.hpp: checked, counted, never a crash), and is the
// assigner of dummy groups to live walkers.
//   lockstep  holds step t's updates until all are in, applies them in
//             LaLearner's order, republishes every shard at version t + 1
//   async     applies batches as they arrive, republishes changed shards
//             every `publish_ms`; after the final EpisodeReport it drains and
//             publishes the whole table at kFinalVersion
// With --checkpoint FILE it writes table, version, counters and the run
// position (run_position.hpp) on its schedule and, started again after a
// crash, resumes the run of its last checkpoint (refusing a checkpoint of
// another game, or one it cannot read, with exit code 2).
//
//   AutomataStore store(options, stop);
//   RunEnd end = store.run();
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "common/net/service.hpp"

namespace lamas::protocol {}
namespace lamas::net {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core

struct StoreOptions {
  NodeOptions node;
  std::uint64_t run_id = 0;        // 0: the first run seen on the domain
  std::string expect_game_hash;    // "" = any
  int publish_ms = 20;             // async: shard publication period
  int stats_ms = 500;              // StoreStats period
  int walker_timeout_ms = 1000;    // a walker silent this long is dropped (issue 5: ~1 s)
  bool verbose = false;
  // Checkpoints (issue 5): "" = none. Written before the version they hold is
  // published, so a restarted store is never behind what anyone has seen when
  // it checkpoints every step (the lockstep default). -1 = the mode's default:
  // lockstep every step, async every second.
  std::string checkpoint;
  std::int64_t checkpoint_every_steps = -1;
  double checkpoint_every_seconds = -1;
  // fsync a checkpoint at most this often (0: every one). Every checkpoint is
  // atomic against process death either way; the interval bounds what a power
  // loss can take back (a store that comes back behind stops the referee with
  // one line). The last checkpoint of a run is always synced.
  double checkpoint_sync_seconds = 1.0;
};

void AddStoreFlags(CLI::App& app, StoreOptions& options);

class AutomataStore {
 public:
  AutomataStore(StoreOptions options, StopSource& stop);
  RunEnd run();

 private:
  StoreOptions options_;
  StopSource& stop_;
};

}  // namespace lamas::net
