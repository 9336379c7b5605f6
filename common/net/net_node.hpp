// File: net_node.hpp
// One process's seat on the DDS domain: its participant (profile resolved as in
// common/dds/profile.hpp) and every lamas topic, plus the first thing every
// process but the referee does: wait for the run's GameSpec.
//
//   NetNode node(options.node);
//   std::optional<RunSpec> spec = AwaitRunSpec(node, stop, expect_hash, /*run_id=*/0);
//   if (!spec) return RunEnd::kStopped;
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "common/dds/participant.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/protocol/run_spec.hpp"
#include "common/net/service.hpp"

namespace lamas::protocol {}
namespace lamas::net {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core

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
};

// Waits for the GameSpec of run `run_id` (0: the first run seen) and checks it
// (FromGameSpec; throws UsageError on a mismatch). nullopt when stopped.
std::optional<RunSpec> AwaitRunSpec(NetNode& node, StopSource& stop,
                                    const std::string& expect_game_hash, std::uint64_t run_id);

// True when `report` is the run's last episode: every process ends on it.
bool IsFinalReport(const RunSpec& spec, const wire::EpisodeReport& report);

// A writer's reliable samples reach its matched readers before it is deleted
// (at most `timeout`).
template <class T>
void Flush(dds::Writer<T>& writer, std::chrono::milliseconds timeout) {
  writer.native().wait_for_acknowledgments(dds::ToDuration(timeout));
}

// "<hostname>-<pid>": a default identity that is unique per process.
std::string DefaultProcessId(const std::string& prefix);

}  // namespace lamas::net
