// File: role_host.hpp
// The thin DDS adapter of the protocol core: runs one role (a state machine of
// common/protocol/machines.hpp) on this process's seat on the domain. It
// creates a reader for every topic the role reads and a writer for every topic
// it writes (TopicsReadBy/TopicsWrittenBy), then loops: wait on the readers
// (or until the role's next timer), hand every taken sample to the role with
// the writer's identity, turn DDS status into InstanceGone and WritersMatched,
// call the role's timer when due, and carry out its effects in order:
// publish -> write, LogLine -> stderr, CheckpointWrite and RunFinished -> the
// caller's handlers. The referee, store and agents are served on DDS's
// receive thread instead, which hands the service thread the writes that
// could wait there (keep-all batches), the writers to create and any
// exception (run() throws it). Time is steady_clock's; nothing else of the
// protocol lives here.
//
//   NetNode node(options.node);
//   AgentMachine agent(config);
//   RoleHost host(node, RoleKind::kAgent, "lamas-agent 0");
//   RunEnd end = host.run(agent, stop);
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "common/net/net_node.hpp"
#include "common/protocol/partition_map.hpp"
#include "common/protocol/role.hpp"

namespace lamas::net {

class RoleHost {
 public:
  struct Handlers {
    std::function<void(const protocol::CheckpointWrite&)> checkpoint;
    std::function<void(const protocol::RunFinished&)> finished;
    std::function<void(const protocol::Payload&)> published;  // after each write
  };

  // `seat`: a store's partition of the table (it reads that partition's
  // reinforcement topic; partitioned stores read shards and stats too).
  RoleHost(NetNode& node, protocol::RoleKind kind, std::string log_prefix, protocol::PartitionId seat = {});
  ~RoleHost();
  RoleHost(const RoleHost&) = delete;
  RoleHost& operator=(const RoleHost&) = delete;

  // Runs `role` until it finishes (then waits, at most 3 s, for its last
  // samples to be acknowledged) or `stop` is requested.
  RunEnd run(protocol::Role& role, StopSource& stop, const Handlers& handlers = {});

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// The steady clock as the protocol's Time.
protocol::Time SteadyNow();

}  // namespace lamas::net
