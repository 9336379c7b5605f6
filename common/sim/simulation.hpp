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
// docs/simulator.md). Disabled: every role call is instant.
struct CostModel {
  bool enabled = false;
  Time per_call{Us(2)};                 // waking a role and handing it one input
  Time store_per_update{Time(40)};      // the store applies one reinforcement
  Time shard_encode_per_automaton{Time(10)};  // MakeShard
  Time shard_decode_per_automaton{Time(12)};  // TableReplica::apply
  Time checkpoint_per_automaton{Time(40)};    // CheckpointFromTable and the write
  Time agent_action{Time(300)};         // RealAction
  Time agent_update{Time(400)};         // RealUpdate
  Time walker_per_update{Time(90)};     // DummyUpdates, per reinforcement
};

struct SimConfig {
  GamePtr game;
  RunConfig config;
  std::uint64_t seed = 1;  // the run's seed (the learning's randomness)
  protocol::RunMode mode = protocol::RunMode::kLockstep;
  int walkers = 3;
  int stores = 1;  // store partitions (issue 14), each its own node and disk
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
  CostModel costs;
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

  // "seed 17: check applied-twice at 1.234567 s: ...\n" and the trace.
  std::string report() const;
};

ScheduleResult RunSchedule(const SimConfig& config, const Reference& reference, std::uint64_t schedule_seed);

}  // namespace lamas::sim
