#include "common/net/automata_store.hpp"

#include <iostream>
#include <map>

#include "common/core/error.hpp"
#include "common/dds/waitset_loop.hpp"
#include "common/protocol/assignment.hpp"
#include "common/net/net_node.hpp"
#include "common/protocol/run_position.hpp"
#include "common/protocol/stall_notice.hpp"
#include "common/protocol/store_core.hpp"
#include "common/protocol/table_replica.hpp"
#include "common/persistence/checkpoint.hpp"
#include "common/persistence/checkpoint_schedule.hpp"
#include "common/persistence/checkpoint_table.hpp"
#include "common/persistence/episode_log.hpp"

namespace lamas::protocol {}
namespace lamas::net {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// The checkpoint's reason to be refused for this run, or "".
std::string RefuseForRun(const proto::StoreCheckpoint& c, const RunSpec& spec, const ProbabilityTable& table) {
  if (c.run_id() != spec.run_id) {
    return "belongs to run " + std::to_string(c.run_id()) + ", not run " + std::to_string(spec.run_id);
  }
  if (std::string why = ValidateAgainst(c, table, spec.game_hash); !why.empty()) return why;
  if (std::string why = RefuseRunConfig(c, spec.config); !why.empty()) return why;
  return ValidatePositions(c, *spec.game);
}

class StoreSession {
 public:
  StoreSession(const StoreOptions& options, NetNode& node, RunSpec spec)
      : options_(options),
        spec_(std::move(spec)),
        shards_(node.shard),
        stats_(node.store_stats),
        assignments_(node.assignment),
        batches_(node.reinforcement),
        ticks_(node.tick),
        heartbeats_(node.heartbeat),
        reports_(node.episode_report),
        transitions_(node.transition),
        table_(*spec_.game),
        layout_(spec_),
        collector_(spec_, layout_, table_),
        position_(spec_),
        changed_(NumShards(spec_), 0),
        roster_(milliseconds(options.walker_timeout_ms)) {
    if (options.checkpoint.empty()) return;
    const bool lockstep = spec_.mode == RunMode::kLockstep;
    const std::int64_t steps = options.checkpoint_every_steps >= 0 ? options.checkpoint_every_steps : (lockstep ? 1 : 0);
    const double seconds = options.checkpoint_every_seconds >= 0 ? options.checkpoint_every_seconds : (lockstep ? 0.0 : 1.0);
    schedule_.emplace(static_cast<std::uint64_t>(steps), seconds, Clock::now());
    writer_.emplace(options.checkpoint, [this](const proto::StoreCheckpoint& c) {
      return RefuseForRun(c, spec_, table_);
    });
  }

  // Throws UsageError (the file is left as it is) when `checkpoint` is not of this run.
  void resume_checked(const proto::StoreCheckpoint& checkpoint) {
    if (std::string why = RefuseForRun(checkpoint, spec_, table_); !why.empty()) {
      throw UsageError("checkpoint " + options_.checkpoint + ": " + why + "; refusing to start over it");
    }
    resume(checkpoint);
  }

  // Continues the run of `checkpoint` (already validated for this run).
  void resume(const proto::StoreCheckpoint& checkpoint) {
    RestoreTable(checkpoint, table_);
    counters_ = CountersFromProto(checkpoint.counters());
    epoch_ = checkpoint.assignment_epoch();
    position_.restore(checkpoint);
    // The log keeps exactly the resumed checkpoint's records (an older file
    // carried them inline: the next checkpoint logs them all).
    episode_log_.emplace(EpisodeLogPathFor(options_.checkpoint), checkpoint.episodes_in_log());
    version_ = checkpoint.version();
    if (spec_.mode == RunMode::kLockstep) collector_.resume_at(checkpoint.version());
    if (schedule_) schedule_->mark(position_.step(), Clock::now());
    resumed_ = true;
    std::cerr << "lamas-store: resumed run " << spec_.run_id << " from " << options_.checkpoint
              << " at version " << version_ << " (step " << position_.step() << ", episode "
              << position_.episode() << ", table " << table_.sha256().substr(0, 12) << ")" << std::endl;
  }

  RunEnd run(StopSource& stop) {
    dds::WaitSetLoop loop;
    StopScope scope(stop, loop);
    for (const dds::ReaderBase* r : std::initializer_list<const dds::ReaderBase*>{
             &batches_, &ticks_, &heartbeats_, &reports_, &transitions_}) {
      loop.attach(*r);
    }
    // A fresh run's first checkpoint: a referee restarted before step 0 is
    // applied finds the run to continue.
    if (writer_ && !resumed_) checkpoint(Clock::now());
    publish_all(version_);
    reassign();
    started_ = Clock::now();
    for (;;) {
      // Batches left behind by a bounded take do not wake the loop again.
      if (loop.wait(milliseconds(more_batches_ ? 0 : 10)).stopped) return RunEnd::kStopped;
      const Clock::time_point now = Clock::now();
      take_heartbeats(now);
      if (roster_.expire(now)) reassign();
      take_ticks_and_transitions();
      take_batches();
      if (spec_.mode == RunMode::kLockstep) apply_lockstep(now);
      if (spec_.mode == RunMode::kAsync) {
        follow_async();
        if (schedule_ && schedule_->due(position_.step(), now)) checkpoint(now);
        if (publish_due(now)) publish_changed(now);
      }
      if (now - last_stats_ >= milliseconds(options_.stats_ms)) publish_stats(now);
      if (final_report_seen()) break;
    }
    if (spec_.mode == RunMode::kAsync) drain(loop);
    if (writer_) checkpoint(Clock::now(), /*last=*/true);
    publish_stats(Clock::now());
    Flush(shards_, milliseconds(3000));
    Flush(stats_, milliseconds(1000));
    summary();
    return RunEnd::kFinished;
  }

 private:
  void take_ticks_and_transitions() {
    for (const wire::Tick& tick : ticks_.take()) {
      if (tick.run_id() != spec_.run_id) continue;
      if (spec_.mode == RunMode::kLockstep) {
        // The referee announces step t + 1 before step t is applied.
        if (tick.step() > collector_.step()) next_ticks_[tick.step()] = tick;
        collector_.on_tick(tick);
      }
      if (writer_ && tick.step() >= position_.step()) ticks_of_[tick.step()] = tick;
    }
    for (const wire::Transition& t : transitions_.take()) {
      if (writer_ && t.run_id() == spec_.run_id && t.step() >= position_.step()) transitions_of_[t.step()] = t;
    }
  }

  // Step t is applied once all its updates are in and, when checkpointing,
  // its transition too (the position after it depends on it); the checkpoint
  // of version t + 1 is on disk before anyone sees that version.
  void apply_lockstep(Clock::time_point now) {
    report_wait(now);
    if (!collector_.complete()) return;
    const std::uint64_t step = collector_.step();
    const auto transition = transitions_of_.find(step);
    if (writer_ && transition == transitions_of_.end()) return;
    const wire::Tick tick = *collector_.tick();
    if (!collector_.try_apply(table_, counters_)) return;
    if (writer_) {
      position_.on_applied(tick, transition->second, layout_, table_);
      forget_before(collector_.step());
      version_ = collector_.step();
      if (schedule_->due(collector_.step(), now)) checkpoint(now);
    }
    publish_all(collector_.step());
    next_ticks_.erase(next_ticks_.begin(), next_ticks_.lower_bound(collector_.step()));
    if (const auto next = next_ticks_.find(collector_.step()); next != next_ticks_.end()) {
      collector_.on_tick(next->second);
    }
  }

  // A stalled step: what it waits for (a walker's or an agent's updates, the
  // tick, or the transition the checkpoint needs).
  void report_wait(Clock::time_point now) {
    const std::uint64_t step = collector_.step();
    if (!stall_.due(step, now)) return;
    std::cerr << "lamas-store: step " << step << ": waiting for ";
    if (!collector_.has_tick()) {
      std::cerr << "the referee's tick";
    } else {
      std::cerr << collector_.expected() - collector_.held_expected() << " of " << collector_.expected()
                << " updates";
      if (writer_ && collector_.complete()) std::cerr << " (all held) and the step's transition";
    }
    std::cerr << "; " << roster_.live().size() << " walker(s) live, assignment epoch " << epoch_ << std::endl;
  }

  // Async: the position follows the referee's steps as their transitions
  // arrive. Both topics are delivered in order, so a held Tick or Transition
  // past the position means the one at the position is gone for good: the
  // position jumps to the next held Tick rather than wait for ever (and hold
  // every later step meanwhile).
  void follow_async() {
    for (;;) {
      const auto tick = ticks_of_.find(position_.step());
      const auto t = transitions_of_.find(position_.step());
      if (tick != ticks_of_.end() && t != transitions_of_.end()) {
        position_.on_applied(tick->second, t->second, layout_, table_);
        forget_before(position_.step());
        continue;
      }
      const bool tick_lost = tick == ticks_of_.end() && !ticks_of_.empty();
      const bool transition_lost = t == transitions_of_.end() && !transitions_of_.empty() &&
                                   transitions_of_.begin()->first > position_.step();
      if (!tick_lost && !transition_lost) break;
      const auto next = ticks_of_.upper_bound(position_.step());
      if (next == ticks_of_.end()) break;
      const std::uint64_t from = position_.step();
      const std::uint64_t skipped = position_.skip_to(next->second);
      forget_before(position_.step());
      skipped_steps_ += skipped;
      if (skipped_steps_ == skipped) {  // said once; the summary has the total
        std::cerr << "lamas-store: steps " << from << ".." << from + skipped - 1
                  << " never reached the store; its run position goes on at step " << position_.step() << std::endl;
      }
    }
  }

  void forget_before(std::uint64_t step) {
    ticks_of_.erase(ticks_of_.begin(), ticks_of_.lower_bound(step));
    transitions_of_.erase(transitions_of_.begin(), transitions_of_.lower_bound(step));
  }

  void checkpoint(Clock::time_point now, bool last = false) {
    const Clock::time_point start = Clock::now();
    const bool sync = last || options_.checkpoint_sync_seconds <= 0 ||
                      Seconds(now - last_sync_) >= options_.checkpoint_sync_seconds;
    proto::StoreCheckpoint c = CheckpointFromTable(table_, spec_.game_hash);
    c.set_run_id(spec_.run_id);
    c.set_algorithm(spec_.config.algorithm);
    c.set_seed(spec_.seed);
    WriteRunConfig(spec_.config, c);
    c.set_version(spec_.mode == RunMode::kLockstep ? collector_.step() : counters_.applied);
    position_.fill(c);
    // A fresh run starts the log afresh; a resumed one continues it (resume()).
    if (!episode_log_) episode_log_.emplace(EpisodeLogPathFor(options_.checkpoint), 0);
    const auto& finished = position_.finished();
    for (std::size_t i = episode_log_->records(); i < finished.size(); ++i) episode_log_->append(finished[i]);
    if (sync) episode_log_->sync();
    for (int g = 0; g < layout_.num_groups(); ++g) c.add_dummy_positions(layout_.position(g));
    *c.mutable_counters() = CountersToProto(counters_);
    c.set_assignment_epoch(epoch_);
    writer_->write(c, sync);
    if (sync) last_sync_ = now;
    schedule_->mark(position_.step(), now);
    ++checkpoints_;
    checkpoint_seconds_ += Seconds(Clock::now() - start);
  }

  void publish_all(std::uint64_t version) {
    version_ = version;
    const std::uint64_t agent_steps = spec_.mode == RunMode::kLockstep ? version : agent_steps_;
    for (std::uint32_t s = 0; s < changed_.size(); ++s) {
      shards_.write(MakeShard(spec_, table_, s, version, agent_steps));
      changed_[s] = 0;
    }
    published_agent_steps_ = agent_steps_;
  }

  // Publishing takes at most about a fifth of the store's time, so a large
  // table does not starve ingest. It is due every publish_ms, and at once
  // when the agents' updates of a new step are in (they wait for them, with
  // a bound: real_agent.hpp) as long as the fifth allows.
  bool publish_due(Clock::time_point now) const {
    if (now >= next_publish_) return true;
    return agent_steps_ > published_agent_steps_ && now >= next_prompt_publish_;
  }

  void publish_changed(Clock::time_point now) {
    version_ = counters_.applied;
    for (std::uint32_t s = 0; s < changed_.size(); ++s) {
      if (!changed_[s]) continue;
      shards_.write(MakeShard(spec_, table_, s, version_, agent_steps_));
      changed_[s] = 0;
    }
    published_agent_steps_ = agent_steps_;
    const Clock::time_point done = Clock::now();
    next_publish_ = done + milliseconds(options_.publish_ms) + 4 * (done - now);
    next_prompt_publish_ = done + 4 * (done - now);
  }

  // Async: the real agents' latest applied steps (their batches' `step` is
  // the transition's step), and the steps all of them have in the table.
  void note_agent_batch(const wire::ReinforcementBatch& batch) {
    const std::string source = batch.source().to_string();
    if (source.rfind("agent-", 0) != 0 || batch.run_id() != spec_.run_id) return;
    std::uint64_t& last = agent_next_step_[source];
    last = std::max<std::uint64_t>(last, batch.step() + 1);
    if (static_cast<int>(agent_next_step_.size()) < spec_.game->num_agents()) return;
    std::uint64_t lowest = ~0ull;
    for (const auto& [name, next] : agent_next_step_) lowest = std::min(lowest, next);
    agent_steps_ = std::max(agent_steps_, lowest);
  }

  void publish_stats(Clock::time_point now) {
    const double dt = Seconds(now - last_stats_);
    const double rate = dt > 0 ? static_cast<double>(counters_.applied - applied_at_stats_) / dt : 0;
    if (rate > peak_rate_) peak_rate_ = rate;
    stats_.write(ToStoreStats(spec_, counters_, version_, rate));
    last_stats_ = now;
    applied_at_stats_ = counters_.applied;
  }

  void take_heartbeats(Clock::time_point now) {
    bool changed = false;
    for (const auto& sample : heartbeats_.take_samples()) {
      if (sample.valid) {
        if (sample.data.run_id() != spec_.run_id) continue;
        walker_of_[sample.instance] = sample.data.walker().to_string();
        changed |= roster_.seen(sample.data.walker().to_string(), now);
        // A restarted store continues the epochs above what walkers hold, or
        // they would ignore its assignments.
        if (sample.data.assignment_epoch() > epoch_) {
          epoch_ = sample.data.assignment_epoch();
          changed = true;
        }
      } else if (!sample.alive) {
        const auto it = walker_of_.find(sample.instance);
        if (it != walker_of_.end()) changed |= roster_.lost(it->second);
      }
    }
    if (changed) reassign();
  }

  void reassign() {
    ++epoch_;
    const std::map<std::string, std::vector<int>> next = AssignGroups(spec_.dummy_groups, roster_.live());
    for (const auto& [walker, groups] : assigned_) {
      if (next.count(walker) == 0) write_assignment(walker, {});
    }
    for (const auto& [walker, groups] : next) write_assignment(walker, groups);
    assigned_ = next;
    if (options_.verbose) {
      std::cerr << "lamas-store: epoch " << epoch_ << ": " << next.size() << " walker(s)\n";
    }
  }

  void write_assignment(const std::string& walker, const std::vector<int>& groups) {
    wire::WalkerAssignment out;
    out.walker(walker);
    out.run_id(spec_.run_id);
    out.epoch(epoch_);
    for (int g : groups) out.dummy_states().push_back(layout_.position(g));
    assignments_.write(out);
  }

  // At most kBatchesPerPass per pass: walkers that send faster than the store
  // applies would otherwise keep one take() going forever, its vector growing
  // without bound and nothing else (ticks, heartbeats, shards) being served.
  void take_batches() {
    const std::vector<wire::ReinforcementBatch> batches = batches_.take(kBatchesPerPass);
    more_batches_ = batches.size() == kBatchesPerPass;
    for (const wire::ReinforcementBatch& batch : batches) {
      if (spec_.mode == RunMode::kLockstep) {
        collector_.on_batch(batch, counters_);
      } else if (ApplyBatch(spec_, batch, table_, counters_, changed_) > 0) {
        note_agent_batch(batch);
      }
      last_batch_ = Clock::now();
    }
  }

  bool final_report_seen() {
    for (const wire::EpisodeReport& report : reports_.take()) {
      if (IsFinalReport(spec_, report)) final_seen_ = true;
    }
    return final_seen_;
  }

  // Async end: apply what is still in flight (the agents' last updates, the
  // walkers' last batches), then publish the final table.
  void drain(dds::WaitSetLoop& loop) {
    const Clock::time_point deadline = Clock::now() + milliseconds(10000);
    last_batch_ = Clock::now();
    while (Clock::now() - last_batch_ < milliseconds(300) && Clock::now() < deadline) {
      if (loop.wait(milliseconds(more_batches_ ? 0 : 20)).stopped) break;
      take_batches();
      ticks_.take();
      heartbeats_.take();
      reports_.take();
    }
    publish_all(kFinalVersion);
  }

  void summary() const {
    const double seconds = Seconds(Clock::now() - started_);
    std::cerr << "lamas-store: run " << spec_.run_id << ": applied " << counters_.applied
              << " updates in " << counters_.batches << " batches (" << seconds << " s, peak "
              << static_cast<std::int64_t>(peak_rate_) << "/s), rejected " << counters_.rejected()
              << ", duplicates " << counters_.duplicates << ", conflicts " << counters_.conflicts
              << ", checkpoints " << checkpoints_ << " (" << checkpoint_seconds_ * 1e3 << " ms)"
              << (resumed_ ? ", resumed" : "")
              << (skipped_steps_ > 0 ? ", position skipped " + std::to_string(skipped_steps_) + " steps" : "") << "\n";
  }

  const StoreOptions& options_;
  RunSpec spec_;
  dds::Writer<wire::AutomatonShard> shards_;
  dds::Writer<wire::StoreStats> stats_;
  dds::Writer<wire::WalkerAssignment> assignments_;
  dds::Reader<wire::ReinforcementBatch> batches_;
  dds::Reader<wire::Tick> ticks_;
  dds::Reader<wire::WalkerHeartbeat> heartbeats_;
  dds::Reader<wire::EpisodeReport> reports_;
  dds::Reader<wire::Transition> transitions_;
  ProbabilityTable table_;
  DummyLayout layout_;
  LockstepCollector collector_;
  RunPosition position_;
  std::optional<CheckpointSchedule> schedule_;
  std::optional<CheckpointWriter> writer_;
  std::optional<EpisodeLogWriter> episode_log_;
  std::map<std::uint64_t, wire::Tick> ticks_of_;
  std::map<std::uint64_t, wire::Tick> next_ticks_;  // lockstep: announced ahead of the collected step
  std::map<std::uint64_t, wire::Transition> transitions_of_;
  std::uint64_t checkpoints_ = 0;
  double checkpoint_seconds_ = 0.0;
  bool resumed_ = false;
  StoreCounters counters_;
  std::vector<std::uint8_t> changed_;
  WalkerRoster roster_;
  std::map<eprosima::fastdds::dds::InstanceHandle_t, std::string> walker_of_;
  std::map<std::string, std::vector<int>> assigned_;
  std::uint64_t epoch_ = 0;
  std::uint64_t version_ = 0;
  bool final_seen_ = false;
  Clock::time_point started_ = Clock::now();
  Clock::time_point last_stats_ = Clock::now();
  Clock::time_point next_publish_ = Clock::now();
  Clock::time_point next_prompt_publish_ = Clock::now();
  std::map<std::string, std::uint64_t> agent_next_step_;
  std::uint64_t agent_steps_ = 0;
  std::uint64_t published_agent_steps_ = 0;
  Clock::time_point last_batch_ = Clock::now();
  static constexpr std::size_t kBatchesPerPass = 16;
  bool more_batches_ = false;
  Clock::time_point last_sync_;  // epoch: the first checkpoint is synced
  std::uint64_t skipped_steps_ = 0;
  StallNotice stall_;
  std::uint64_t applied_at_stats_ = 0;
  double peak_rate_ = 0.0;
};

}  // namespace

void AddStoreFlags(CLI::App& app, StoreOptions& options) {
  AddNodeFlags(app, options.node);
  app.add_option("--run-id", options.run_id, "serve this run only (0: the first run seen)");
  app.add_option("--expect-game-hash", options.expect_game_hash,
                 "refuse a run whose game has another SHA-256");
  app.add_option("--publish-ms", options.publish_ms, "async: shard publication period")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--stats-ms", options.stats_ms, "StoreStats period")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--walker-timeout-ms", options.walker_timeout_ms,
                 "drop a walker silent this long (liveliness loss drops it sooner)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_flag("--verbose", options.verbose, "log walker reassignments");
  app.add_option("--checkpoint", options.checkpoint,
                 "checkpoint file: written on the schedule below, resumed from when it exists");
  app.add_option("--checkpoint-every-steps", options.checkpoint_every_steps,
                 "checkpoint after this many steps (0: off; default: lockstep 1, async 0)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--checkpoint-sync-seconds", options.checkpoint_sync_seconds,
                 "fsync a checkpoint at most this often (0: every one; each is atomic against a crash "
                 "of the process either way, the interval bounds what a power loss takes back)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--checkpoint-every-seconds", options.checkpoint_every_seconds,
                 "checkpoint after this many seconds (0: off; default: lockstep 0, async 1)")
      ->check(CLI::NonNegativeNumber);
}

AutomataStore::AutomataStore(StoreOptions options, StopSource& stop)
    : options_(std::move(options)), stop_(stop) {}

RunEnd AutomataStore::run() {
  // The frame and checksum are checked before joining the domain, so a file
  // that cannot be read is refused at once; a good .prev is used instead.
  std::optional<proto::StoreCheckpoint> found;
  if (!options_.checkpoint.empty()) {
    std::string why;
    found = LoadLatestCheckpoint(options_.checkpoint, &why);
    if (!found && !why.empty()) throw UsageError(why + "; refusing to start over it");
    if (!why.empty()) std::cerr << "lamas-store: " << why << std::endl;
  }
  const std::uint64_t run_id = options_.run_id != 0 ? options_.run_id : found ? found->run_id() : 0;
  NetNode node(options_.node);
  std::optional<RunSpec> spec = AwaitRunSpec(node, stop_, options_.expect_game_hash, run_id);
  if (!spec) return RunEnd::kStopped;
  StoreSession session(options_, node, std::move(*spec));
  if (found) session.resume_checked(*found);
  return session.run(stop_);
}

}  // namespace lamas::net
