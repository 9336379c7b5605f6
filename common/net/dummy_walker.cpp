#include "common/net/dummy_walker.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>

#include "common/cli/range_checks.hpp"
#include "common/core/error.hpp"
#include "common/net/net_node.hpp"
#include "common/net/role_host.hpp"
#include "common/net/role_metrics.hpp"
#include "common/net/run_directory.hpp"
#include "common/protocol/machines.hpp"

namespace lamas::protocol {}
namespace lamas::net {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
void AddWalkerFlags(CLI::App& app, WalkerOptions& options) {
  AddNodeFlags(app, options.node);
  AddMetricsFlags(app, options.metrics);
  app.add_option("--id", options.id, "this walker's id (default: walker-<host>-<pid>)");
  app.add_option("--run-id", options.run_id, "join this run only (0: the first run seen)");
  app.add_option("--expect-game-hash", options.expect_game_hash,
                 "refuse a run whose game has another SHA-256");
  app.add_option("--heartbeat-ms", options.heartbeat_ms, "heartbeat period")
      ->capture_default_str()
      ->check(InRange(10, 1000));
  app.add_option("--batch", options.batch,
                 "async: reinforcements per batch sample (the default fills one UDP datagram; "
                 "a larger sample would travel in fragments)")
      ->capture_default_str()
      ->check(InRange(8, protocol::kWalkerBatchSize));
  app.add_option("--sweeps-per-step", options.sweeps_per_step,
                 "async: at most this many sweeps over the groups per real step (0: no cap)")
      ->capture_default_str()
      ->check(AtLeast(0));
  app.add_option("--nice", options.nice,
                 "lower this process's CPU priority by N at start (nice(2); lamas launch gives "
                 "async walkers 10)")
      ->capture_default_str()
      ->check(InRange(0, 19));
  app.add_flag("--verbose", options.verbose, "log assignments");
}

DummyWalker::DummyWalker(WalkerOptions options, StopSource& stop) : options_(std::move(options)), stop_(stop) {
  if (options_.id.empty()) options_.id = DefaultProcessId("walker");
}

RunEnd DummyWalker::run() {
  if (options_.nice > 0) {
    errno = 0;
    if (::nice(options_.nice) == -1 && errno != 0) {
      throw RuntimeFailure("--nice " + std::to_string(options_.nice) + ": " + std::strerror(errno));
    }
  }
  // The metrics port first: one in use is refused before waiting for a run.
  MetricsEndpoint endpoint(options_.metrics);
  if (options_.node.run.empty()) options_.node.run = JoinOnlyRun(options_.node, stop_, "lamas-walker " + options_.id);
  if (options_.node.run.empty()) return RunEnd::kStopped;
  CheckRunName(options_.node.run);
  NetNode node(options_.node);
  WalkerConfig config;
  config.id = options_.id;
  config.run_id = options_.run_id;
  config.expect_game_hash = options_.expect_game_hash;
  config.heartbeat = std::chrono::milliseconds(options_.heartbeat_ms);
  config.batch = options_.batch;
  config.sweeps_per_step = options_.sweeps_per_step;
  config.incarnation = FreshIncarnation();
  config.verbose = options_.verbose;
  WalkerMachine walker(config);
  WalkerMetrics metrics(endpoint.registry(), walker);
  RoleHost::Handlers handlers;
  handlers.published = [&](const Payload& p) { metrics.observe(p); };
  const std::string name = "lamas-walker " + options_.id;
  const RunEnd end = RoleHost(node, RoleKind::kWalker, name).run(walker, stop_, handlers);
  if (end == RunEnd::kFinished) {
    std::cerr << name << ": sent " << walker.reinforcements_sent() << " reinforcements";
    if (walker.spec() != nullptr && walker.spec()->partitions > 1) {
      std::cerr << ", " << walker.reinforcements_off_home() << " of them off its home store partition";
    }
    std::cerr << "\n";
  }
  return end;
}

}  // namespace lamas::net
