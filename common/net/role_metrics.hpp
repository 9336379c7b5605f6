// File: role_metrics.hpp
// The Prometheus metrics of each service (served by metrics_endpoint.hpp),
// read off what the roles already count: every observe() is called from the
// RoleHost's loop (RoleHost::Handlers::published, after each write), so the
// figures are those the role has just put on the wire.
//
//   store    lamas_store_updates_applied_total, lamas_store_batches_total,
//            lamas_store_updates_rejected_total{reason=...} (one series per
//            rejection counter of CounterFields()), lamas_store_table_version,
//            lamas_walkers_live, lamas_checkpoint_write_seconds (histogram)
//            - from each StoreStats sample the store publishes
//   referee  lamas_referee_steps_total, lamas_referee_episodes_total - the
//            run's position (a resumed run goes on from its checkpoint, as the
//            store's counters do)
//   agent    lamas_agent_round_trip_seconds (histogram: action -> transition)
//   walker   lamas_walker_reinforcements_sent_total, ..._off_home_total (to a
//            store partition other than the one it sends most to)
//
//   MetricsEndpoint endpoint(options.metrics);
//   StoreMetrics metrics(endpoint.registry(), store);
//   handlers.published = [&](const Payload& p) { metrics.observe(p); };
#pragma once

#include <cstdint>
#include <vector>

#include "common/protocol/machines.hpp"
#include "common/protocol/role.hpp"

namespace prometheus {
class Counter;
class Gauge;
class Histogram;
class Registry;
}  // namespace prometheus

namespace lamas::net {

class StoreMetrics {
 public:
  StoreMetrics(prometheus::Registry& registry, const protocol::StoreMachine& store);
  void observe(const protocol::Payload& published);
  void observe_checkpoint(double seconds);

 private:
  const protocol::StoreMachine& store_;
  // One per CounterFields() entry (nullptr: not exported), in its order.
  std::vector<prometheus::Counter*> counters_;
  prometheus::Gauge& version_;
  prometheus::Gauge& walkers_;
  prometheus::Histogram& checkpoint_;
};

class RefereeMetrics {
 public:
  explicit RefereeMetrics(prometheus::Registry& registry);
  void observe(const protocol::Payload& published);

 private:
  prometheus::Counter& steps_;
  prometheus::Counter& episodes_;
};

class AgentMetrics {
 public:
  AgentMetrics(prometheus::Registry& registry, const protocol::AgentMachine& agent);
  void observe(const protocol::Payload& published);

 private:
  const protocol::AgentMachine& agent_;
  std::size_t seen_ = 0;  // round trips observed so far
  prometheus::Histogram& round_trip_;
};

class WalkerMetrics {
 public:
  WalkerMetrics(prometheus::Registry& registry, const protocol::WalkerMachine& walker);
  void observe(const protocol::Payload& published);

 private:
  const protocol::WalkerMachine& walker_;
  prometheus::Counter& sent_;
  prometheus::Counter& off_home_;
};

}  // namespace lamas::net
