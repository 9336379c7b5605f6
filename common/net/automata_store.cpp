#include "common/net/automata_store.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>

#include "common/cli/range_checks.hpp"
#include "common/core/error.hpp"
#include "common/net/net_node.hpp"
#include "common/net/role_host.hpp"
#include "common/net/role_metrics.hpp"
#include "common/net/run_directory.hpp"
#include "common/persistence/checkpoint.hpp"
#include "common/persistence/checkpoint_table.hpp"
#include "common/persistence/episode_log.hpp"
#include "common/persistence/step_log.hpp"
#include "common/protocol/machines.hpp"

namespace lamas::protocol {}
namespace lamas::net {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

namespace fs = std::filesystem;

// Carries out the store's CheckpointWrite effects on the files beside
// --checkpoint: the episode log first (append-only), then the checkpoint
// (atomic replace, the previous kept as .prev; the step log emptied after
// it) or, between full lockstep checkpoints, the step's record appended to the
// step log.
class CheckpointFiles {
 public:
  CheckpointFiles(std::string path, std::uint64_t logged, const StoreMachine& store, int partition)
      : path_(std::move(path)), logged_(logged), store_(store), partition_(static_cast<std::uint32_t>(partition)) {}

  // Returns the seconds this write took.
  double write(const CheckpointWrite& w) {
    const auto start = std::chrono::steady_clock::now();
    if (!log_) log_.emplace(EpisodeLogPathFor(path_), logged_);
    if (!writer_) {
      writer_.emplace(path_, [this](const proto::StoreCheckpoint& c) -> std::string {
        if (c.run_id() != store_.spec()->run_id) return "belongs to run " + std::to_string(c.run_id());
        if (c.partition() != partition_) return "is of store partition " + std::to_string(c.partition());
        return ValidateAgainst(c, *store_.table(), store_.spec()->game_hash);
      });
    }
    for (const proto::EpisodeRecord& record : w.append) log_->append(record);
    if (w.sync) log_->sync();
    if (w.step) {
      if (!steps_) steps_.emplace(StepLogPathFor(path_));
      steps_->append(*w.step);
      if (w.sync) steps_->sync();
      ++steps_logged_;
    } else {
      writer_->write(w.checkpoint, w.sync);
      // Only a store that logs steps has a log to empty (a log left by an
      // earlier process too: its records are at or below this checkpoint).
      if (!steps_ && fs::exists(StepLogPathFor(path_))) steps_.emplace(StepLogPathFor(path_));
      if (steps_) steps_->restart();
      ++writes_;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    seconds_ += seconds;
    return seconds;
  }
  std::uint64_t writes() const { return writes_; }  // full checkpoints
  std::uint64_t steps_logged() const { return steps_logged_; }
  double seconds() const { return seconds_; }

 private:
  std::string path_;
  std::uint64_t logged_;
  const StoreMachine& store_;
  std::uint32_t partition_;
  std::optional<EpisodeLogWriter> log_;
  std::optional<CheckpointWriter> writer_;
  std::optional<StepLogWriter> steps_;
  std::uint64_t writes_ = 0;
  std::uint64_t steps_logged_ = 0;
  double seconds_ = 0.0;
};

}  // namespace

void AddStoreFlags(CLI::App& app, StoreOptions& options) {
  AddNodeFlags(app, options.node);
  AddMetricsFlags(app, options.metrics);
  app.add_option("--run-id", options.run_id, "serve this run only (0: the first run seen)");
  app.add_option("--expect-game-hash", options.expect_game_hash,
                 "refuse a run whose game has another SHA-256");
  app.add_option("--publish-ms", options.publish_ms, "async: shard publication period")
      ->capture_default_str()
      ->check(Above(0));
  app.add_option("--stats-ms", options.stats_ms, "StoreStats period")
      ->capture_default_str()
      ->check(Above(0));
  app.add_option("--walker-timeout-ms", options.walker_timeout_ms,
                 "drop a walker silent this long (liveliness loss drops it sooner)")
      ->capture_default_str()
      ->check(Above(0));
  app.add_option("--max-walker-lag", options.max_walker_lag,
                 "async: an agent's update of step t waits (at most " +
                     protocol::WalkerLagWaitText() +
                     ") until the walkers' dummy work of the steps before t + 1 - N is in (-1: "
                     "never waits)")
      ->capture_default_str()
      ->check(AtLeast(-1));
  app.add_option("--walker-pace", options.walker_pace,
                 "async: the walkers' --sweeps-per-step, the dummy work a step calls for (0: no "
                 "cap, no waiting)")
      ->capture_default_str()
      ->check(AtLeast(0));
  app.add_flag("--verbose", options.verbose, "log walker reassignments");
  app.add_option("--partition", options.partition,
                 "serve partition i of K (i/K, from 0): the run's table is split by state over K stores "
                 "(lamas launch --stores K); the run's GameSpec must say K")
      ->capture_default_str();
  app.add_option("--checkpoint", options.checkpoint,
                 "checkpoint file: written on the schedule below, resumed from when it exists");
  app.add_option("--checkpoint-every-steps", options.checkpoint_every_steps,
                 "checkpoint after this many steps (0: off; default: lockstep 1, async 0)")
      ->check(AtLeast(0));
  app.add_option("--checkpoint-sync-seconds", options.checkpoint_sync_seconds,
                 "fsync a checkpoint at most this often (0: every one; each is atomic against a crash "
                 "of the process either way, the interval bounds what a power loss takes back)")
      ->capture_default_str()
      ->check(AtLeast(0));
  app.add_option("--checkpoint-every-seconds", options.checkpoint_every_seconds,
                 "checkpoint after this many seconds (0: off; default: lockstep 0, async 1)")
      ->check(AtLeast(0));
  app.add_option(
         "--full-checkpoint-every-steps", options.full_checkpoint_every_steps,
         "lockstep: write the whole table every N checkpointed steps and log only each step's "
         "changes between (1: the whole table every time)")
      ->capture_default_str()
      ->check(Above(0));
}

AutomataStore::AutomataStore(StoreOptions options, StopSource& stop)
    : options_(std::move(options)), stop_(stop) {}

RunEnd AutomataStore::run() {
  StoreConfig config;
  // The frame and checksum are checked before joining the domain, so a file
  // that cannot be read is refused at once; a good .prev is used instead.
  if (!options_.checkpoint.empty()) {
    std::string why;
    int replayed = 0;
    std::optional<proto::StoreCheckpoint> found =
        LoadLatestCheckpoint(options_.checkpoint, &why, {}, &replayed);
    if (!found && !why.empty()) throw UsageError(why + "; refusing to start over it");
    if (!why.empty()) std::cerr << "lamas-store: " << why << std::endl;
    if (replayed > 0) {
      std::cerr << "lamas-store: " << replayed
                << " step(s) logged after the full checkpoint replayed from "
                << StepLogPathFor(options_.checkpoint) << std::endl;
    }
    if (found) config.resume = Resumed{std::move(*found)};
  }
  const PartitionId seat = ParsePartition(options_.partition, "--partition");
  config.partition = seat.index;
  config.partitions = seat.count;
  config.run_id = options_.run_id;
  config.expect_game_hash = options_.expect_game_hash;
  config.publish_period = std::chrono::milliseconds(options_.publish_ms);
  config.stats_period = std::chrono::milliseconds(options_.stats_ms);
  config.walker_timeout = std::chrono::milliseconds(options_.walker_timeout_ms);
  config.max_walker_lag = options_.max_walker_lag;
  config.walker_pace = options_.walker_pace;
  config.checkpoint = !options_.checkpoint.empty();
  config.checkpoint_every_steps = options_.checkpoint_every_steps;
  config.checkpoint_every_seconds = options_.checkpoint_every_seconds;
  config.checkpoint_sync_seconds = options_.checkpoint_sync_seconds;
  config.full_checkpoint_every_steps = options_.full_checkpoint_every_steps;
  config.verbose = options_.verbose;
  const std::uint64_t logged = config.resume ? config.resume->checkpoint.episodes_in_log() : 0;
  // The metrics port first: one in use is refused before waiting for a run.
  MetricsEndpoint endpoint(options_.metrics);
  if (options_.node.run.empty()) options_.node.run = JoinOnlyRun(options_.node, stop_, "lamas-store");
  if (options_.node.run.empty()) return RunEnd::kStopped;
  CheckRunName(options_.node.run);
  NetNode node(options_.node);
  StoreMachine store(std::move(config));
  StoreMetrics metrics(endpoint.registry(), store);
  CheckpointFiles files(options_.checkpoint, logged, store, seat.index);
  RoleHost::Handlers handlers;
  handlers.checkpoint = [&](const CheckpointWrite& w) { metrics.observe_checkpoint(files.write(w)); };
  handlers.published = [&](const Payload& p) { metrics.observe(p); };
  const std::string prefix = seat.count > 1 ? "lamas-store " + PartitionText(seat) : "lamas-store";
  const RunEnd end = RoleHost(node, RoleKind::kStore, prefix, seat).run(store, stop_, handlers);
  if (end == RunEnd::kFinished && files.writes() > 0) {
    std::cerr << "lamas-store: " << files.writes() << " checkpoints";
    if (files.steps_logged() > 0) std::cerr << " and " << files.steps_logged() << " logged steps";
    std::cerr << " written in " << files.seconds() * 1e3 << " ms\n";
  }
  return end;
}

}  // namespace lamas::net
