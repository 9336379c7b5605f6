// File: net_node.hpp
// One process's seat on the DDS domain: its participant (profile resolved as in
// common/dds/profile.hpp) and every lamas topic; common/net/role_host.hpp runs
// a role on it.
//
//   NetNode node(options.node);
//   RunEnd end = RoleHost(node, RoleKind::kWalker, "lamas-walker").run(walker, stop);
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "common/dds/participant.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/protocol/run_spec.hpp"
#include "common/net/service.hpp"

namespace lamas::net {

class NetNode {
 public:
  explicit NetNode(const NodeOptions& options);

  dds::Participant participant;
  dds::Topic<wire::GameSpec> game_spec;
  dds::Topic<wire::Tick> tick;
  dds::Topic<wire::AgentAction> action;
  dds::Topic<wire::Transition> transition;
  dds::Topic<wire::ReinforcementBatch> reinforcement;
  dds::Topic<wire::AutomatonShard> shard;
  dds::Topic<wire::StoreStats> store_stats;
  dds::Topic<wire::WalkerHeartbeat> heartbeat;
  dds::Topic<wire::WalkerAssignment> assignment;
  dds::Topic<wire::EpisodeReport> episode_report;

  // The reinforcement topic of store partition `partition` (0: `reinforcement`),
  // created on first use.
  const dds::Topic<wire::ReinforcementBatch>& reinforcement_of(int partition);

 private:
  std::map<int, dds::Topic<wire::ReinforcementBatch>> partition_reinforcement_;
};

// A fresh identity for this process start (batches are deduplicated by it).
std::uint64_t FreshIncarnation();

// A writer's reliable samples reach its matched readers before it is deleted
// (at most `timeout`).
template <class T>
void Flush(dds::Writer<T>& writer, std::chrono::milliseconds timeout) {
  writer.native().wait_for_acknowledgments(dds::ToDuration(timeout));
}

// "<hostname>-<pid>": a default identity that is unique per process.
std::string DefaultProcessId(const std::string& prefix);

}  // namespace lamas::net
