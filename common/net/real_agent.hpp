// File: real_agent.hpp
// A real-agent process (design section 2): agent i of the game. It learns the
// run from GameSpec and keeps a replica of the table from the store's shards.
// On Tick(t) it answers with its action drawn from its automaton in
// Tick.old_state (lockstep: from the table at version t, the start of step t);
// on Transition(t) it sends its one reinforcement (Eq. 13) to the store. Both
// answers are pure functions of (seed, step, table), so answering a repeated
// Tick or Transition again is harmless.
// Async: its replica applies each of its own updates as it makes it and
// again over every shard the store publishes without it
// (AutomatonShard.agent_next_steps), so its table always holds all its own
// updates; it answers Tick(t) once it has reinforced the step it answered
// last and the store's table holds the agents' updates up to step
// t - 1 - max_staleness (AutomatonShard.agent_steps): a bound on the dummy
// work its table may lack, since the walkers' batches queue at the store with
// the agents'. It waits at most staleness_wait_ms: a table tens of steps old,
// without the agent's own last updates, made async learning fall into the
// collision loop of GG1 far more often than in process (docs/dds-figures.md,
// async quality). The wait is a bound, not a lock: a store restarted without
// some updates does not stop the run.
//
//   RealAgent agent(options, stop);   // options.agent = 0
//   RunEnd end = agent.run();         // until the final EpisodeReport
// The logic is AgentMachine's (common/protocol/machines.hpp); this process hosts it
// on a DDS participant (role_host.hpp).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "common/net/metrics_endpoint.hpp"
#include "common/net/service.hpp"

namespace lamas::net {

struct AgentOptions {
  NodeOptions node;
  MetricsOptions metrics;  // --metrics-port, --metrics-address
  int agent = 0;
  std::uint64_t run_id = 0;
  std::string expect_game_hash;
  int max_staleness = 0;         // async: steps the agents' own updates may lag
  int staleness_wait_ms = 250;   // async: longest wait for them
};

void AddAgentFlags(CLI::App& app, AgentOptions& options);

class RealAgent {
 public:
  RealAgent(AgentOptions options, StopSource& stop);
  RunEnd run();

 private:
  AgentOptions options_;
  StopSource& stop_;
};

}  // namespace lamas::net
