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
//
//   AutomataStore store(options, stop);
//   RunEnd end = store.run();
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "common/net/service.hpp"

namespace lamas::net {

struct StoreOptions {
  NodeOptions node;
  std::uint64_t run_id = 0;        // 0: the first run seen on the domain
  std::string expect_game_hash;    // "" = any
  int publish_ms = 20;             // async: shard publication period
  int stats_ms = 500;              // StoreStats period
  int walker_timeout_ms = 1500;    // a walker silent this long is dropped
  bool verbose = false;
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
