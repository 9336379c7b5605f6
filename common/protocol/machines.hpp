// File: machines.hpp
// The four networked roles as state machines (role.hpp), and what each is
// configured with. Timings are durations of the node's own clock.
//
//   referee  owns the game and the run: plays the episodes with the same
//            EpisodeDriver as `lamas train` (common/algorithms/episode_driver.hpp)
//   store    the probability table's single writer: applies reinforcement
//            batches, publishes shards, assigns dummy groups to walkers,
//            checkpoints
//   agent    one real agent: answers each Tick with its action and each
//            Transition with its reinforcement
//   walker   computes the dummy groups the store assigns to it
//
// The store, agents and walkers need nothing but the GameSpec on the wire
// (they refuse one of another protocol version or game hash: UsageError).
//
//   RefereeMachine referee(RefereeConfig{.spec = MakeRunSpec(game, config, seed, mode, run_id)});
//   StoreMachine store(StoreConfig{.checkpoint = true});
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "common/automata/probability_table.hpp"
#include "common/protocol/role.hpp"
#include "common/protocol/run_spec.hpp"

namespace lamas::protocol {

using std::chrono::milliseconds;

// The store's checkpoint a restarted role continues from, with the finished
// episodes' records read back from its episode log.
struct Resumed {
  proto::StoreCheckpoint checkpoint;  // episodes() filled from the log
};

struct RefereeConfig {
  RunSpec spec;                       // run_id set (never 0)
  int wait_walkers = 0;               // walkers that must hold groups before step 0
  Time walker_grace = std::chrono::seconds(5);  // no walker this long: steps go on entropy-only
  Time retick = milliseconds(500);    // a stalled step is re-announced this often
  Time startup_timeout = std::chrono::seconds(120);  // RuntimeFailure when peers never come
  Time agent_timeout = std::chrono::seconds(2);      // a silent agent is reported
  Time agent_give_up = std::chrono::seconds(120);    // ... and then the run fails (RuntimeFailure)
  bool track_nash = true;             // judge the greedy policy after every episode
  std::optional<Resumed> resume;      // lockstep: continue the store's checkpointed run
};

class RefereeMachine;
class StoreMachine;
class AgentMachine;
class WalkerMachine;

struct StoreConfig {
  std::uint64_t run_id = 0;           // 0: the first run seen
  std::string expect_game_hash;       // "" = any
  Time publish_period = milliseconds(20);  // async shard publication
  Time stats_period = milliseconds(500);
  Time walker_timeout = milliseconds(1000);  // a walker silent this long is dropped
  bool checkpoint = false;            // emit CheckpointWrite effects
  std::int64_t checkpoint_every_steps = -1;  // -1: lockstep 1, async 0
  double checkpoint_every_seconds = -1;      // -1: lockstep 0, async 1
  double checkpoint_sync_seconds = 1.0;      // sync at most this often (0: every one)
  std::optional<Resumed> resume;      // the checkpoint found at start, if any
};

struct AgentConfig {
  int agent = 0;
  std::uint64_t run_id = 0;           // 0: the first run seen
  std::string expect_game_hash;
  int max_staleness = 0;              // async: steps the agents' own updates may lag
  Time staleness_wait = milliseconds(250); // async: the longest wait for that table
};

struct WalkerConfig {
  std::string id;                     // unique on the domain
  std::uint64_t run_id = 0;           // 0: the first run seen
  std::string expect_game_hash;
  Time heartbeat = milliseconds(200);
  int batch = 2048;                   // async: reinforcements per batch
  double sweeps_per_step = 1.0;       // async: pace cap (0: none)
  std::uint64_t incarnation = 0;      // fresh per process start (batches are deduplicated by it)
};

}  // namespace lamas::protocol
