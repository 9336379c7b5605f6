// File: fault_plan.hpp
// What one schedule does to the run, drawn from its seed before it starts:
// the network's faults (latency jitter and spikes, loss, duplication,
// reordering, partitions between two nodes for a while, clock offsets and
// drifts) and the processes' (crashes, host power losses, restarts, walkers
// joining and leaving). Everything happens inside a fault window, so the run
// must finish a bounded time after `last_fault` (liveness).
//
//   FaultPlan plan = MakeFaultPlan(ParseFaults("all"), {.agents = 2, .walkers = 3, ...}, window, rng);
#pragma once

#include <string>
#include <vector>

#include "common/protocol/run_spec.hpp"
#include "common/sim/network.hpp"
#include "common/sim/sim_rng.hpp"
#include "common/sim/sim_time.hpp"

namespace lamas::sim {

struct FaultOptions {
  bool network = false;
  bool crash = false;
};
// "none" | "network" | "crash" | "all"; throws UsageError naming --faults.
FaultOptions ParseFaults(const std::string& value);
const char* FaultsName(FaultOptions faults);

struct Topology {
  int agents = 2;
  int walkers = 0;
  int stores = 1;       // store partitions
  protocol::RunMode mode = protocol::RunMode::kLockstep;
};

enum class Target { kReferee, kStore, kAgent, kWalker };
const char* TargetName(Target target);

struct PlannedCrash {
  Time at{0};
  Target target = Target::kStore;
  int index = 0;          // which agent or walker
  Time down_for{0};       // until the restart
  bool power_loss = false;  // the host loses power: unsynced writes are gone
};

struct PlannedPartition {
  Time from{0};
  Time until{0};
  Target a = Target::kStore;
  int a_index = 0;
  Target b = Target::kWalker;
  int b_index = 0;
};

// A scenario's crash: right after the store's checkpoint of step `step`
// (lockstep; before the shards of that version go out).
struct StepCrash {
  std::uint64_t step = 0;
  Target target = Target::kStore;
  int index = 0;
  Time down_for = Ms(300);
};

// A scenario's loss: the first sample of `topic` to `to` whose step (tick,
// transition, batch), version (shard), epoch (assignment) or episode (report)
// is `number`.
struct PlannedLoss {
  Topic topic = Topic::kTick;
  Target to = Target::kStore;
  int to_index = 0;
  std::uint64_t number = 0;
};

struct FaultPlan {
  LinkModel link;
  double clock_offset_max_s = 0.0;  // each node's clock offset is drawn from +-this
  double clock_drift_max_ppm = 0.0;
  bool rogue = false;               // a participant of another run sends samples now and then
  std::vector<PlannedPartition> partitions;
  std::vector<PlannedCrash> crashes;
  std::vector<Time> joins;          // a new walker (walkers + k) joins
  std::vector<std::pair<Time, int>> leaves;  // walker index leaves for good
  std::vector<StepCrash> step_crashes;
  std::vector<PlannedLoss> losses;
  Time last_fault{0};               // the end of the last fault (a heal, a restart)
};

// Any walker may leave, every one of them too (a lockstep store then computes
// the dummies itself); only lockstep referees crash (async runs do not resume: run_spec.hpp);
// power losses only hit async stores (a lockstep store that lost a step it
// published cannot continue the run by design).
FaultPlan MakeFaultPlan(FaultOptions faults, const Topology& topology, Time window, SimRng& rng);

}  // namespace lamas::sim
