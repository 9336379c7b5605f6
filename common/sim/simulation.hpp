// File: simulation.hpp
// One fault schedule of the whole networked topology, in process: a referee,
// an automata store (with a simulated disk), n real agents, w dummy walkers
// (more may join, some leave), a monitor sink and, under network faults, a
// rogue participant of another run, all on the simulated network and clocks
// of cluster.hpp, under the FaultPlan drawn from the schedule's seed.
//
// Every schedule checks (design section 4), naming the first violation:
//   table           after every delivery that changed the store's table: every
//                   probability finite, in [0, 1], each vector summing to 1
//   applied-twice   the store never applied more updates than the distinct valid
//                   reinforcements delivered to it from this run's writers
//   other-run       a sample of another run never changes the store's table and
//                   never makes a role publish
//   assignment      a walker's updates touch only dummy states of the latest
//                   assignment delivered to it
//   liveness        the run ends within a bounded simulated time after the last
//                   fault, and every role finishes after it
//   reports         every episode reported exactly once
//   end-state       lockstep: the in-process table_sha256 and per-episode
//                   metrics (`lamas train --runs 1`); async: a valid table
//   usage-error / internal-error   a role refused its configuration or broke a contract
//
//   SimConfig config{.game = LoadGame("gg1"), .config = run_config, .seed = 1, .walkers = 3,
//                    .faults = ParseFaults("all")};
//   const Reference reference = RunReference(config);
//   ScheduleResult r = RunSchedule(config, reference, /*schedule_seed=*/17);
//   if (!r.passed) std::cerr << r.report();
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/algorithms/learner.hpp"
#include "common/protocol/run_spec.hpp"
#include "common/sim/fault_counts.hpp"
#include "common/sim/fault_plan.hpp"
#include "common/sim/role_factory.hpp"
#include "common/sim/sim_time.hpp"

namespace lamas::sim {

// What the roles' processing costs in simulated time (issue 9, Build 9): the
// measured costs of the real components (tests/bench/sim_costs_bench.cpp,
// CPU time, median of 3 repetitions, re-measured 2026-12-20 on the 2-core VM
// after the partitioned store: docs/scaling.md). per_call is not measured
// by the bench (the host's wake-up and sample hand-over). Disabled: every
// role call is instant.
struct CostModel {
  bool enabled = false;
  Time per_call{Us(2)};                 // waking a role and handing it one input
  Time store_per_update{Time(295)};     // the store applies one reinforcement (BM_StoreApplyPerUpdate)
  Time shard_encode_per_automaton{Time(2)};   // MakeShard (BM_ShardEncodePerAutomaton)
  Time shard_decode_per_automaton{Time(10)};  // TableReplica::apply (BM_ShardDecodePerAutomaton)
  Time checkpoint_per_automaton{Time(71)};    // CheckpointFromTable and the write (BM_CheckpointPerAutomaton)
  Time agent_action{Time(22)};          // RealAction (BM_AgentAction)
  Time agent_update{Time(340)};         // RealUpdate (BM_AgentUpdate)
  Time walker_per_update{Time(42)};     // DummyUpdates, per reinforcement (BM_WalkerPerUpdate)
};

// Where the processes go over `hosts` hosts (SimConfig::hosts > 0).
enum class Placement : std::uint8_t {
  kSpread,      // round-robin over every host, WAN between any two
  kGameHost,    // the referee and the agents share host 0, the rest round-robin over the others
  kDatacenter,  // as kGameHost, and each store partition on its own host in host 0's site (LAN)
};

struct SimConfig {
  GamePtr game;
  RunConfig config;
  std::uint64_t seed = 1;  // the run's seed (the learning's randomness)
  protocol::RunMode mode = protocol::RunMode::kLockstep;
  int walkers = 3;
  int stores = 1;  // store partitions (issue 14), each its own node and disk
  int max_staleness = 0;  // async: the agents' AgentConfig::max_staleness
  FaultOptions faults;
  const RoleFactory* factory = nullptr;  // nullptr: the real machines
  bool keep_trace = false;               // every event, not only the last trace_tail
  std::size_t trace_tail = 40;
  // Where the processes run (Build 9): `hosts` hosts (0: one per process),
  // processes spread round-robin; `wan` one-way latency between two hosts,
  // drawn per host pair from [wan_min, wan_max] (0: the LinkModel's).
  int hosts = 0;
  Time wan_min{0};
  Time wan_max{0};
  Placement placement = Placement::kSpread;
  CostModel costs;
  // The `table` check after every delivery that changed a store's table
  // (false: only the end state's, for large tables in scaling runs: the
  // check walks the whole table, which is a third of the CPU on 16x16).
  bool check_table_every_change = true;
  // A scenario's own plan instead of one drawn from the schedule's seed
  // (its last_fault is the scenario's to set).
  std::optional<FaultPlan> plan;
};

// The in-process run the lockstep end state must equal (`lamas train --runs 1`).
struct Reference {
  std::vector<EpisodeMetrics> episodes;
  std::string table_sha256;
  std::uint64_t steps = 0;
};
Reference RunReference(const SimConfig& config);

struct ScheduleResult {
  std::uint64_t seed = 0;
  bool passed = false;
  std::string check;    // the invariant that failed ("" when passed)
  std::string message;
  Time failed_at{0};
  std::vector<std::string> trace;  // the last events (all with keep_trace)
  FaultCounts faults;
  Time simulated{0};
  std::uint64_t events = 0;
  std::uint64_t steps = 0;          // real steps the referee played
  std::uint64_t store_applied = 0;  // updates the stores applied (their last incarnations, summed)
  std::uint64_t store_own_dummy_updates = 0;  // ... of them computed by the stores themselves (no walker live)
  std::uint64_t walker_updates = 0;           // reinforcements the walkers sent (last incarnations)
  std::uint64_t walker_updates_off_home = 0;  // ... of them to a partition other than the walker's home
  std::string table_sha256;         // the referee's final table
  Time finished_at{0};              // when the referee finished the run
  Time store_busy{0};               // the busiest store's simulated processing time (CostModel)
  // Simulated processing time (CostModel) by role kind, every incarnation:
  // the busiest node of the kind and the kind's total. Divided by
  // finished_at, a node's busy fraction: near 1, that role bounds the run.
  struct KindBusy {
    Time max{0};
    Time total{0};
    int nodes = 0;
    void add(Time t) { max = std::max(max, t); total += t; ++nodes; }
  };
  KindBusy referee_busy, stores_busy, agents_busy, walkers_busy;

  // "seed 17: check applied-twice at 1.234567 s: ...\n" and the trace.
  std::string report() const;
};

ScheduleResult RunSchedule(const SimConfig& config, const Reference& reference, std::uint64_t schedule_seed);

}  // namespace lamas::sim
