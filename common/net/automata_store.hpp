// File: automata_store.hpp
// The lamas-store process: the store role (common/protocol/machines.hpp,
// StoreMachine: the probability table's single writer) on a DDS participant
// (role_host.hpp). This file adds what is process-level: flags, the
// checkpoint file found at start (a corrupted or truncated one is refused
// with one line and exit code 2 unless its .prev is good), and the files the
// role's CheckpointWrite effects go to (the checkpoint, atomically replaced,
// and the append-only episode log beside it).
//
//   AutomataStore store(options, stop);
//   RunEnd end = store.run();
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "common/net/metrics_endpoint.hpp"
#include "common/net/service.hpp"
#include "common/protocol/machines.hpp"

namespace lamas::net {

struct StoreOptions {
  NodeOptions node;
  MetricsOptions metrics;  // --metrics-port, --metrics-address
  std::uint64_t run_id = 0;        // 0: the first run seen on the domain
  std::string expect_game_hash;    // "" = any
  int publish_ms = 20;             // async: shard publication period
  int stats_ms = 500;              // StoreStats period
  int walker_timeout_ms = 1000;    // a walker silent this long is dropped (issue 5: ~1 s)
  int max_walker_lag = protocol::kMaxWalkerLag;  // async: StoreConfig::max_walker_lag (-1: off)
  // async: the walkers' --sweeps-per-step (0: no cap, no pacing)
  double walker_pace = protocol::kWalkerPace;
  bool verbose = false;
  std::string partition = "0/1";   // --partition i/K: this store's part of the table (issue 14)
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
  // Lockstep (one partition): the whole table is written every this many
  // checkpointed steps and each step between is appended to the step log
  // (common/persistence/step_log.hpp); 1: the whole table every time.
  std::int64_t full_checkpoint_every_steps = protocol::kFullCheckpointEverySteps;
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
