#include "common/net/dummy_walker.hpp"

#include <algorithm>
#include <functional>
#include <iostream>
#include <map>
#include <optional>

#include "common/net/net_node.hpp"
#include "common/protocol/stall_notice.hpp"
#include "common/protocol/step_rules.hpp"
#include "common/protocol/table_replica.hpp"

namespace lamas::protocol {}
namespace lamas::net {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

class WalkerSession {
 public:
  WalkerSession(const WalkerOptions& options, NetNode& node, RunSpec spec)
      : options_(options),
        spec_(std::move(spec)),
        ticks_(node.tick),
        shards_(node.shard),
        assignments_(node.assignment),
        reports_(node.episode_report),
        batches_(node.reinforcement),
        heartbeats_(node.heartbeat),
        replica_(spec_),
        layout_(spec_),
        K_(spec_.config.K, spec_.config.K_growth),
        async_base_(Mix64(std::hash<std::string>()(options.id)) << 24) {
    for (const dds::ReaderBase* r : std::initializer_list<const dds::ReaderBase*>{
             &ticks_, &shards_, &assignments_, &reports_}) {
      loop_.attach(*r);
    }
  }

  RunEnd run(StopSource& stop) {
    StopScope scope(stop, loop_);
    const bool lockstep = spec_.mode == RunMode::kLockstep;
    for (;;) {
      const bool idle = lockstep || !may_play();
      if (loop_.wait(idle ? milliseconds(options_.heartbeat_ms / 2) : milliseconds(0)).stopped) {
        return RunEnd::kStopped;
      }
      take();
      if (Clock::now() >= next_beat_) heartbeat();
      if (final_) return finish();
      if (lockstep) {
        play_tick();
      } else if (!idle) {
        play_async();
      }
    }
  }

 private:
  void take() {
    for (const wire::AutomatonShard& shard : shards_.take()) replica_.apply(shard);
    for (wire::Tick& tick : ticks_.take()) {
      if (tick.run_id() != spec_.run_id) continue;
      // A walker that joins mid-run paces itself from the step it joins at,
      // not from step 0 (a burst of catch-up sweeps would over-train its groups).
      if (!tick_) sweep_ = std::max<std::uint64_t>(sweep_, tick.step());
      // Lockstep: the referee announces step t + 1 before step t's table is
      // out, so a step still waiting for its table must not be replaced.
      if (spec_.mode == RunMode::kLockstep) due_[tick.step()] = tick;
      tick_ = std::move(tick);
    }
    for (const wire::WalkerAssignment& a : assignments_.take()) {
      if (a.walker() != options_.id || a.run_id() != spec_.run_id || a.epoch() <= epoch_) continue;
      epoch_ = a.epoch();
      groups_.clear();
      cursor_ = 0;
      for (std::int32_t state : a.dummy_states()) {
        if (state >= 0 && state < spec_.game->num_states() && layout_.group_at(state) >= 0) {
          groups_.push_back(layout_.group_at(state));
        }
      }
      if (tick_ && spec_.mode == RunMode::kLockstep) due_[tick_->step()] = *tick_;  // recompute the current step for the new groups
      if (options_.verbose) {
        std::cerr << "lamas-walker " << options_.id << ": epoch " << epoch_ << ", "
                  << groups_.size() << " group(s)\n";
      }
    }
    for (const wire::EpisodeReport& report : reports_.take()) final_ |= IsFinalReport(spec_, report);
  }

  void heartbeat() {
    wire::WalkerHeartbeat beat;
    beat.walker(options_.id);
    beat.run_id(spec_.run_id);
    beat.beat(beats_++);
    beat.assignment_epoch(epoch_);
    beat.reinforcements_sent(sent_);
    heartbeats_.write(beat);
    next_beat_ = Clock::now() + milliseconds(options_.heartbeat_ms);
  }

  // Lockstep: every acting assigned group of the current Tick, as one batch.
  void play_tick() {
    // Steps the table has passed were applied without this walker's help.
    while (!due_.empty() && replica_.complete() && due_.begin()->first < replica_.min_version()) {
      due_.erase(due_.begin());
    }
    if (due_.empty()) return;
    const wire::Tick tick = due_.begin()->second;
    if (!replica_.at_version(tick.step())) return report_wait(tick.step());
    due_.erase(due_.begin());
    if (!tick.dummies_act() || groups_.empty()) return;
    mine_.clear();
    for (int g : layout_.acting(tick.old_state(), true)) {
      if (std::find(groups_.begin(), groups_.end(), g) != groups_.end()) mine_.push_back(g);
    }
    updates_.clear();
    DummyUpdates(spec_, replica_.table(), layout_, K_.at(tick.episode()), tick.step(), mine_, updates_);
    send(tick.step());
  }

  // A stalled step: the table version this walker waits for.
  void report_wait(std::uint64_t step) {
    if (!stall_.due(step, Clock::now())) return;
    std::cerr << "lamas-walker " << options_.id << ": step " << step << ": waiting for the store's table (replica "
              << replica_.describe() << ")" << std::endl;
  }

  // Async: the next `batch` reinforcements, round robin over the groups; a
  // group on the real agents' latest state skips its turn (S6). A batch also
  // ends where the pace cap stops the walker, so nothing waits in it.
  void play_async() {
    const StateId real_state = tick_ ? tick_->old_state() : kNoState;
    const double K = K_.at(tick_ ? tick_->episode() : 0);
    const auto per_group = static_cast<std::size_t>(spec_.game->num_agents());
    updates_.clear();
    // Anchored groups stand on distinct states, so at most one group per sweep skips.
    for (std::size_t turn = 0; turn < 2 * groups_.size() + static_cast<std::size_t>(options_.batch) &&
                               updates_.size() + per_group <= static_cast<std::size_t>(options_.batch);
         ++turn) {
      if (!may_play()) break;
      const int g = groups_[cursor_];
      if (++cursor_ == groups_.size()) {
        cursor_ = 0;
        ++sweep_;
      }
      if (layout_.position(g) == real_state) continue;
      DummyUpdates(spec_, replica_.table(), layout_, K, async_base_ + sweep_, std::span<const int>(&g, 1),
                   updates_);
    }
    if (!updates_.empty()) send(replica_.min_version());
  }

  // A new sweep starts only within the pace cap.
  bool may_play() const {
    if (groups_.empty() || !replica_.complete()) return false;
    if (cursor_ != 0 || options_.sweeps_per_step <= 0) return true;
    const double steps = tick_ ? static_cast<double>(tick_->step() + 1) : 0.0;
    return static_cast<double>(sweep_) < options_.sweeps_per_step * steps;
  }

  void send(std::uint64_t step) {
    wire::ReinforcementBatch batch;
    batch.source(options_.id);
    batch.run_id(spec_.run_id);
    batch.game_hash(spec_.game_hash);
    batch.step(step);
    batch.batch(batches_sent_++);
    auto& out = batch.reinforcements();
    out.reserve(updates_.size());
    for (const PendingUpdate& u : updates_) out.push_back(ToWire(u));
    batches_.write(batch);
    sent_ += updates_.size();
  }

  RunEnd finish() {
    Flush(batches_, milliseconds(3000));
    std::cerr << "lamas-walker " << options_.id << ": sent " << sent_ << " reinforcements in "
              << batches_sent_ << " batches\n";
    return RunEnd::kFinished;
  }

  const WalkerOptions& options_;
  RunSpec spec_;
  dds::Reader<wire::Tick> ticks_;
  dds::Reader<wire::AutomatonShard> shards_;
  dds::Reader<wire::WalkerAssignment> assignments_;
  dds::Reader<wire::EpisodeReport> reports_;
  dds::Writer<wire::ReinforcementBatch> batches_;
  dds::Writer<wire::WalkerHeartbeat> heartbeats_;
  dds::WaitSetLoop loop_;
  TableReplica replica_;
  DummyLayout layout_;
  KSchedule K_;
  std::uint64_t async_base_;
  std::optional<wire::Tick> tick_;
  std::map<std::uint64_t, wire::Tick> due_;  // lockstep: announced steps not yet played
  bool final_ = false;
  std::uint64_t epoch_ = 0;
  std::vector<int> groups_;
  std::vector<int> mine_;
  std::vector<PendingUpdate> updates_;
  std::size_t cursor_ = 0;
  std::uint64_t sweep_ = 0;
  std::uint64_t beats_ = 0;
  std::uint64_t sent_ = 0;
  std::uint64_t batches_sent_ = 0;
  StallNotice stall_;
  Clock::time_point next_beat_ = Clock::now();
};

}  // namespace

void AddWalkerFlags(CLI::App& app, WalkerOptions& options) {
  AddNodeFlags(app, options.node);
  app.add_option("--id", options.id, "this walker's id (default: walker-<host>-<pid>)");
  app.add_option("--run-id", options.run_id, "join this run only (0: the first run seen)");
  app.add_option("--expect-game-hash", options.expect_game_hash,
                 "refuse a run whose game has another SHA-256");
  app.add_option("--heartbeat-ms", options.heartbeat_ms, "heartbeat period")
      ->capture_default_str()
      ->check(CLI::Range(10, 1000));
  app.add_option("--batch", options.batch, "async: reinforcements per batch sample")
      ->capture_default_str()
      ->check(CLI::Range(8, 4000));
  app.add_option("--sweeps-per-step", options.sweeps_per_step,
                 "async: at most this many sweeps over the groups per real step (0: no cap)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--verbose", options.verbose, "log assignments");
}

DummyWalker::DummyWalker(WalkerOptions options, StopSource& stop) : options_(std::move(options)), stop_(stop) {
  if (options_.id.empty()) options_.id = DefaultProcessId("walker");
}

RunEnd DummyWalker::run() {
  NetNode node(options_.node);
  std::optional<RunSpec> spec = AwaitRunSpec(node, stop_, options_.expect_game_hash, options_.run_id);
  if (!spec) return RunEnd::kStopped;
  WalkerSession session(options_, node, std::move(*spec));
  return session.run(stop_);
}

}  // namespace lamas::net
