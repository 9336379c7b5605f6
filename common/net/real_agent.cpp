#include "common/net/real_agent.hpp"

#include <iostream>

#include "common/cli/range_checks.hpp"
#include "common/net/net_node.hpp"
#include "common/net/run_directory.hpp"
#include "common/net/role_host.hpp"
#include "common/net/role_metrics.hpp"
#include "common/protocol/machines.hpp"
#include "common/protocol/referee_report.hpp"

namespace lamas::protocol {}
namespace lamas::net {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
void AddAgentFlags(CLI::App& app, AgentOptions& options) {
  AddNodeFlags(app, options.node);
  AddMetricsFlags(app, options.metrics);
  app.add_option("--agent", options.agent, "which real agent this process plays (0-based)")
      ->capture_default_str()
      ->check(AtLeast(0));
  app.add_option("--run-id", options.run_id, "join this run only (0: the first run seen)");
  app.add_option("--expect-game-hash", options.expect_game_hash,
                 "refuse a run whose game has another SHA-256");
  app.add_option("--max-staleness", options.max_staleness,
                 "async: steps the store's table may lag behind the agents, whose own updates are "
                 "always in theirs")
      ->capture_default_str()
      ->check(AtLeast(0));
  app.add_option("--staleness-wait-ms", options.staleness_wait_ms,
                 "async: the longest wait for that table before acting anyway")
      ->capture_default_str()
      ->check(AtLeast(0));
}

RealAgent::RealAgent(AgentOptions options, StopSource& stop) : options_(std::move(options)), stop_(stop) {}

RunEnd RealAgent::run() {
  // The metrics port first: one in use is refused before waiting for a run.
  MetricsEndpoint endpoint(options_.metrics);
  if (options_.node.run.empty()) options_.node.run = JoinOnlyRun(options_.node, stop_, "lamas-agent");
  if (options_.node.run.empty()) return RunEnd::kStopped;
  CheckRunName(options_.node.run);
  NetNode node(options_.node);
  AgentConfig config;
  config.agent = options_.agent;
  config.run_id = options_.run_id;
  config.expect_game_hash = options_.expect_game_hash;
  config.max_staleness = options_.max_staleness;
  config.staleness_wait = std::chrono::milliseconds(options_.staleness_wait_ms);
  config.incarnation = FreshIncarnation();
  AgentMachine agent(config);
  AgentMetrics metrics(endpoint.registry(), agent);
  RoleHost::Handlers handlers;
  handlers.published = [&](const Payload& p) { metrics.observe(p); };
  const std::string name = "lamas-agent " + std::to_string(options_.agent);
  const RunEnd end = RoleHost(node, RoleKind::kAgent, name).run(agent, stop_, handlers);
  if (end == RunEnd::kFinished) {
    const std::vector<double>& rtt = agent.round_trips_us();
    std::cerr << name << ": " << rtt.size() << " steps, action->transition p50 " << Percentile(rtt, 0.5)
              << " us, p99 " << Percentile(rtt, 0.99) << " us\n";
  }
  return end;
}

}  // namespace lamas::net
