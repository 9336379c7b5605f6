#include "common/net/referee.hpp"

#include <unistd.h>

#include <iostream>
#include <utility>

#include "common/cli/range_checks.hpp"
#include "common/core/error.hpp"
#include "common/experiments/progress.hpp"
#include "common/experiments/train_outputs.hpp"
#include "common/net/net_node.hpp"
#include "common/net/run_directory.hpp"
#include "common/net/role_host.hpp"
#include "common/net/role_metrics.hpp"
#include "common/persistence/checkpoint.hpp"
#include "common/protocol/machines.hpp"
#include "common/protocol/referee_report.hpp"

namespace lamas::protocol {}
namespace lamas::net {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core

void AddRefereeFlags(CLI::App& app, RefereeOptions& options) {
  AddNodeFlags(app, options.node);
  AddMetricsFlags(app, options.metrics);
  app.add_option("--run-id", options.run_id, "the run's identifier (0: a fresh one)");
  app.add_option("--stores", options.stores,
                 "store partitions the table is split by state over (each a lamas-store --partition i/K)")
      ->capture_default_str()
      ->check(CLI::Range(1, kMaxPartitions));
  app.add_option("--wait-walkers", options.wait_walkers,
                 "walkers that must hold groups before step 0 (0: whoever is there after --start-grace)")
      ->capture_default_str()
      ->check(AtLeast(0));
  app.add_option("--start-grace", options.start_grace_s,
                 "with --wait-walkers 0: seconds step 0 waits for the walkers present to be assigned")
      ->capture_default_str()
      ->check(AtLeast(0));
  app.add_option("--walker-grace", options.walker_grace_s,
                 "async: seconds without any walker before a step goes on entropy-only")
      ->capture_default_str();
  app.add_option("--retick-ms", options.retick_ms, "re-announce a stalled step this often")
      ->capture_default_str()
      ->check(Above(0));
  app.add_option("--startup-timeout", options.startup_timeout_s,
                 "seconds to wait for the store, the agents and the walkers")
      ->capture_default_str()
      ->check(Above(0));
  app.add_option("--out", options.out, "write episodes.csv, summary.json, policy.txt/.tsv here");
  app.add_flag("--json", options.json, "print the summary as one JSON object on stdout");
  app.add_flag("!--no-track-nash", options.track_nash,
               "skip judging the greedy policy after every episode (faster for big games)");
  app.add_option("--resume-from", options.resume_from,
                 "the store's checkpoint: when it exists, continue the run it holds (lockstep)");
  app.add_option("--agent-timeout", options.agent_timeout_s,
                 "seconds without an agent's action before it is reported missing")
      ->capture_default_str()
      ->check(Above(0));
  app.add_option("--agent-give-up", options.agent_give_up_s,
                 "seconds without an agent's action before the run stops")
      ->capture_default_str()
      ->check(Above(0));
}

Referee::Referee(RefereeOptions options, StopSource& stop) : options_(std::move(options)), stop_(stop) {}

namespace {

// The store's checkpoint of this run's game, seed and algorithm, or nullopt
// when there is none (a fresh run). Throws UsageError when there is one this
// referee cannot continue; the file is never touched.
std::optional<proto::StoreCheckpoint> FindResumable(const RefereeOptions& o, const RunSpec& spec) {
  if (o.resume_from.empty()) return std::nullopt;
  const auto exists = [](const std::string& p) { return ::access(p.c_str(), F_OK) == 0; };
  if (!exists(o.resume_from) && !exists(BackupPathFor(o.resume_from))) return std::nullopt;
  const std::string leave = "; the checkpoint is left as it is";
  std::string why;
  std::optional<proto::StoreCheckpoint> found =
      LoadLatestCheckpoint(o.resume_from, &why, [&](const proto::StoreCheckpoint& c) { return ResumeRefusal(c, spec); });
  if (!found) throw UsageError("cannot resume " + o.resume_from + ": " + why + leave);
  if (!why.empty()) std::cerr << "lamas-referee: " << why << std::endl;
  return found;
}

}  // namespace

RunEnd Referee::run() {
  RunSpec probe = MakeRunSpec(options_.game, options_.config, options_.seed, options_.mode, 1, options_.stores);
  std::optional<proto::StoreCheckpoint> resumable = FindResumable(options_, probe);
  if (resumable) options_.run_id = resumable->run_id();
  if (options_.run_id == 0) options_.run_id = FreshRunId();
  RefereeConfig config;
  config.spec = MakeRunSpec(options_.game, options_.config, options_.seed, options_.mode, options_.run_id,
                            options_.stores);
  config.wait_walkers = options_.wait_walkers;
  config.start_grace = std::chrono::duration_cast<Time>(std::chrono::duration<double>(options_.start_grace_s));
  config.walker_grace = std::chrono::duration_cast<Time>(std::chrono::duration<double>(options_.walker_grace_s));
  config.retick = std::chrono::milliseconds(options_.retick_ms);
  config.startup_timeout = std::chrono::seconds(options_.startup_timeout_s);
  config.agent_timeout = std::chrono::duration_cast<Time>(std::chrono::duration<double>(options_.agent_timeout_s));
  config.agent_give_up = std::chrono::duration_cast<Time>(std::chrono::duration<double>(options_.agent_give_up_s));
  config.track_nash = options_.track_nash;
  if (resumable) config.resume = Resumed{std::move(*resumable)};
  if (options_.node.run.empty()) options_.node.run = FreshRunName();
  CheckRunName(options_.node.run);
  config.run_name = options_.node.run;
  MetricsEndpoint endpoint(options_.metrics);
  RefereeMetrics metrics(endpoint.registry());
  NetNode node(options_.node);
  RefereeMachine referee(std::move(config));
  const RunSpec& spec = referee.spec();
  ProgressBar progress("episodes", spec.config.episodes, options_.progress);
  RoleHost::Handlers handlers;
  handlers.published = [&](const Payload& p) {
    metrics.observe(p);
    if (std::holds_alternative<wire::EpisodeReport>(p)) progress.advance();
  };
  handlers.finished = [&](const RunFinished& f) {
    RunOutcome outcome = FinishOutcome(*spec.game, f.episodes, f.nash, referee.table());
    const TrainReport report = MakeTrainReport(spec, std::move(outcome), f.wall_seconds, options_.track_nash);
    if (!options_.out.empty()) WriteTrainOutputs(options_.out, report, f.figures_json);
    if (options_.json) std::cout << SummaryJson(report, f.figures_json) << std::endl;
  };
  return RoleHost(node, RoleKind::kReferee, "lamas-referee").run(referee, stop_, handlers);
}

}  // namespace lamas::net
