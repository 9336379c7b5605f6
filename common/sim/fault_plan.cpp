#include "common/sim/fault_plan.hpp"

#include <algorithm>
#include <tuple>

#include "common/core/error.hpp"

namespace lamas::sim {

FaultOptions ParseFaults(const std::string& value) {
  if (value == "none") return {};
  if (value == "network") return {.network = true};
  if (value == "crash") return {.crash = true};
  if (value == "all") return {.network = true, .crash = true};
  throw UsageError("--faults must be none, network, crash or all (got '" + value + "')");
}

const char* FaultsName(FaultOptions faults) {
  if (faults.network && faults.crash) return "all";
  if (faults.network) return "network";
  if (faults.crash) return "crash";
  return "none";
}

const char* TargetName(Target target) {
  switch (target) {
    case Target::kReferee: return "referee";
    case Target::kStore: return "store";
    case Target::kAgent: return "agent";
    case Target::kWalker: return "walker";
  }
  return "?";
}

namespace {

// Any role node: the referee, a store partition, an agent or an initial walker.
std::pair<Target, int> AnyNode(const Topology& t, SimRng& rng) {
  const std::uint64_t n = 1 + static_cast<std::uint64_t>(t.stores + t.agents + t.walkers);
  const auto k = static_cast<int>(rng.below(n));
  if (k == 0) return {Target::kReferee, 0};
  if (k < 1 + t.stores) return {Target::kStore, k - 1};
  if (k < 1 + t.stores + t.agents) return {Target::kAgent, k - 1 - t.stores};
  return {Target::kWalker, k - 1 - t.stores - t.agents};
}

// One of the store partitions (no draw when there is one).
int AnyStore(const Topology& t, SimRng& rng) {
  return t.stores > 1 ? static_cast<int>(rng.below(static_cast<std::uint64_t>(t.stores))) : 0;
}

}  // namespace

FaultPlan MakeFaultPlan(FaultOptions faults, const Topology& topology, Time window, SimRng& rng) {
  FaultPlan plan;
  const auto in_window = [&] { return rng.between(Ms(1), std::max(window, Ms(2))); };
  const auto note_end = [&](Time end) { plan.last_fault = std::max(plan.last_fault, end); };
  if (faults.network) {
    LinkModel& l = plan.link;
    l.jitter = rng.between(Us(20), Ms(2));
    l.spike = 0.02 * rng.uniform();
    l.loss = 0.05 * rng.uniform();
    l.duplicate = 0.05 * rng.uniform();
    l.reorder = 0.1 * rng.uniform();
    plan.clock_offset_max_s = 30.0;
    plan.clock_drift_max_ppm = 300.0;
    plan.rogue = true;
    const auto partitions = rng.below(4);
    for (std::uint64_t i = 0; i < partitions; ++i) {
      PlannedPartition p;
      p.from = in_window();
      p.until = p.from + rng.between(Ms(10), Ms(2500));
      std::tie(p.a, p.a_index) = AnyNode(topology, rng);
      do {
        std::tie(p.b, p.b_index) = AnyNode(topology, rng);
      } while (p.b == p.a && p.b_index == p.a_index);
      note_end(p.until);
      plan.partitions.push_back(p);
    }
  }
  if (faults.crash) {
    const bool lockstep = topology.mode == protocol::RunMode::kLockstep;
    const auto crashes = 1 + rng.below(4);
    for (std::uint64_t i = 0; i < crashes; ++i) {
      PlannedCrash c;
      c.at = in_window();
      c.down_for = rng.between(Ms(50), Ms(1500));
      // The store and the referee hold the run: half the crashes are theirs.
      do {
        const double u = rng.uniform();
        if (u < 0.3) {
          c.target = Target::kStore;
          c.index = AnyStore(topology, rng);
        } else if (u < 0.5) {
          c.target = Target::kReferee;
          c.index = 0;
        } else {
          std::tie(c.target, c.index) = AnyNode(topology, rng);
        }
        // An async referee is not restarted (a lockstep one continues from
        // the store's checkpoint, partition 0's over several partitions).
      } while (c.target == Target::kReferee && !lockstep);
      c.power_loss = c.target == Target::kStore && !lockstep && rng.chance(0.3);
      note_end(c.at + c.down_for);
      plan.crashes.push_back(c);
    }
    const auto joins = rng.below(3);
    for (std::uint64_t i = 0; i < joins; ++i) {
      plan.joins.push_back(in_window());
      note_end(plan.joins.back());
    }
    std::vector<int> may_leave;
    for (int w = 0; w < topology.walkers; ++w) may_leave.push_back(w);
    const auto leaves = std::min<std::uint64_t>(rng.below(3), may_leave.size());
    for (std::uint64_t i = 0; i < leaves; ++i) {
      const auto k = static_cast<std::size_t>(rng.below(may_leave.size()));
      plan.leaves.push_back({in_window(), may_leave[k]});
      note_end(plan.leaves.back().first);
      may_leave.erase(may_leave.begin() + static_cast<std::ptrdiff_t>(k));
    }
  }
  return plan;
}

}  // namespace lamas::sim
