// File: dummy_walker.hpp
// A dummy-walker process (design section 2, S6): it computes the stigmergic
// dummy agents of the dummy groups the store assigns to it, on its replica of
// the table, and sends their reinforcements to the store in batches. It needs
// only the DDS domain: the game and the run arrive on GameSpec, and it refuses
// (UsageError, exit 2) a run whose protocol version or game hash it does not
// match.
//   lockstep  on Tick(t), with the table at version t, it plays every acting
//             assigned group (PlayActor, actor g + 1) and sends one batch
//             (a Tick announced ahead of its table waits its turn); a
//             new assignment or a repeated Tick makes it send again (the
//             store drops duplicates, S7 makes them identical)
//   async     it loops over its groups at its own pace on the latest table,
//             `batch` reinforcements per sample; the keep-all reliable topic
//             turns a saturated store into back-pressure. `sweeps_per_step`
//             caps the pace at that many sweeps over its groups per real step
//             (1: as many dummy updates as in process, which keeps learning
//             quality; 0: no cap, for ingest throughput)
// It heartbeats every `heartbeat_ms`, so the assigner sees it join and leave.
// `nice` lowers its CPU priority at start: an async walker's work is off the
// step's critical path (referee -> agents -> store -> agents), so on cores it
// shares with those roles it should wait for them, not they for it.
//
//   DummyWalker walker(options, stop);
//   RunEnd end = walker.run();   // until the final EpisodeReport
// The logic is WalkerMachine's (common/protocol/machines.hpp); this process hosts it
// on a DDS participant (role_host.hpp).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "common/net/metrics_endpoint.hpp"
#include "common/net/service.hpp"
#include "common/protocol/machines.hpp"
#include "common/protocol/shard_view.hpp"

namespace lamas::net {

struct WalkerOptions {
  NodeOptions node;
  MetricsOptions metrics;  // --metrics-port, --metrics-address
  std::string id;                 // "" = walker-<host>-<pid>
  std::uint64_t run_id = 0;
  std::string expect_game_hash;
  int heartbeat_ms = 200;
  int batch = protocol::kWalkerBatchSize;  // async: reinforcements per sample (one datagram)
  double sweeps_per_step = protocol::kWalkerPace;  // async: 0 = no cap
  int nice = 0;                   // added to the process's niceness at start (nice(2))
  bool verbose = false;
};

void AddWalkerFlags(CLI::App& app, WalkerOptions& options);

class DummyWalker {
 public:
  DummyWalker(WalkerOptions options, StopSource& stop);
  RunEnd run();

 private:
  WalkerOptions options_;
  StopSource& stop_;
};

}  // namespace lamas::net
