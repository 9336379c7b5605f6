// The automata store (machines.hpp): the single writer of the probability
// table. It learns the run from GameSpec, publishes the table as keyed shards,
// applies the reinforcement batches of agents and walkers (store_core.hpp:
// checked, counted, never a crash), and assigns dummy groups to live walkers.
//   lockstep  holds step t's updates until all are in, applies them in
//             LaLearner's order, republishes every shard at version t + 1;
//             with no walker live it computes the acting dummy groups'
//             updates itself (S7: whoever computes a group computes the
//             same), so a step never depends on which walkers exist
//   async     applies batches as they arrive (each (source, incarnation,
//             batch) once), republishes changed shards every publish_period;
//             after the final EpisodeReport it drains what is still in flight
//             and publishes the whole table at kFinalVersion
// With checkpoints on, it emits CheckpointWrite with the table, version,
// counters and run position (run_position.hpp) on its schedule, before the
// version it holds is published (so a restarted store is never behind what
// anyone has seen when it checkpoints every step, the lockstep default), and,
// configured with the checkpoint found at start, resumes that run (refusing a
// checkpoint of another run or game: UsageError).
//
// Partitioned (issue 14): store p of K applies, publishes and checkpoints only
// the automata of its states (partition_map.hpp) and refuses the rest
// (not_owned). Partition 0 assigns the walkers, each preferably to the
// partition its groups' states are in. With K > 1 a store keeps a replica of
// the other partitions' shards to compute its own dummy groups when no walker
// is live. In lockstep partition 0 follows the run position as the single
// store does, its finished episodes' entropies taken from the referee's
// EpisodeReports (run_position.hpp), and keeps each pending step's Transition;
// a restarted referee continues from partition 0's checkpoint while every
// partition recovers its own part of the table. The others, and every async
// partition, keep only their part and their pending step.
#include <algorithm>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "common/algorithms/episode_driver.hpp"
#include "common/core/error.hpp"
#include "common/core/number_text.hpp"
#include "common/persistence/checkpoint_schedule.hpp"
#include "common/persistence/checkpoint_table.hpp"
#include "common/protocol/assignment.hpp"
#include "common/protocol/machines.hpp"
#include "common/protocol/run_position.hpp"
#include "common/protocol/spec_gate.hpp"
#include "common/protocol/stall_notice.hpp"
#include "common/protocol/store_core.hpp"
#include "common/protocol/table_replica.hpp"

namespace lamas::protocol {
namespace {

double Seconds(Time t) { return std::chrono::duration<double>(t).count(); }

// Whether store `partition` follows the run position (run_position.hpp), for
// its checkpoint: what a restarted referee continues from. The single store
// does; over several partitions, partition 0 of a lockstep run.
bool FollowsRun(const RunSpec& spec, int partition) {
  return spec.partitions == 1 || (spec.mode == RunMode::kLockstep && partition == 0);
}

// Lockstep over several partitions: why the checkpoint's pending step cannot
// be held again, or "". Its updates must be of this partition's automata, with
// actions of those automata and betas in [0, 1], at the checkpoint's step and
// a state the step can start from (a hand-made file would otherwise index past
// the table).
std::string RefusePending(const proto::StoreCheckpoint& c, const RunSpec& spec, int partition,
                          const ProbabilityTable& table) {
  if (!c.has_pending() || spec.mode != RunMode::kLockstep || spec.partitions == 1) return "";
  const proto::PendingStep& p = c.pending();
  const std::string step = "pending step " + std::to_string(p.step());
  if (p.step() != c.version()) return step + " is not the checkpoint's step " + std::to_string(c.version());
  if (std::string why = CheckState(p.old_state(), *spec.game, step + ": old_state"); !why.empty()) return why;
  if (p.actions_size() != p.automata_size() || p.betas_size() != p.automata_size()) {
    return step + " holds " + std::to_string(p.automata_size()) + " automata, " + std::to_string(p.actions_size()) +
           " actions and " + std::to_string(p.betas_size()) + " betas";
  }
  const AutomatonRange own = PartitionMap(spec).automata(partition);
  for (int i = 0; i < p.automata_size(); ++i) {
    const std::uint32_t a = p.automata(i);
    const std::string update = step + ": update " + std::to_string(i) + " names automaton " + std::to_string(a);
    if (!own.holds(a)) {
      return update + ", not one of partition " + PartitionText({partition, spec.partitions}) + "'s automata " +
             std::to_string(own.first) + ".." + std::to_string(own.end - 1);
    }
    const int actions = table.num_actions(static_cast<AutomatonId>(a));
    if (p.actions(i) >= static_cast<std::uint32_t>(actions)) {
      return update + " with action " + std::to_string(p.actions(i)) + " of its " + std::to_string(actions);
    }
    if (!(p.betas(i) >= 0.0 && p.betas(i) <= 1.0)) return update + " with a beta outside [0, 1]";
  }
  if (p.has_transition()) {
    try {
      FromTransition(spec, PendingTransition(spec.run_id, p));
    } catch (const UsageError& e) {
      return step + ": its kept " + std::string(e.what());
    }
  }
  return "";
}

// The checkpoint's reason to be refused for this run, or "".
std::string RefuseForRun(const proto::StoreCheckpoint& c, const RunSpec& spec, int partition,
                         const ProbabilityTable& table) {
  if (c.run_id() != spec.run_id) {
    return "belongs to run " + std::to_string(c.run_id()) + ", not run " + std::to_string(spec.run_id);
  }
  const PartitionId held{static_cast<int>(c.partition()), std::max(1, static_cast<int>(c.partitions()))};
  if (held.index != partition || held.count != spec.partitions) {
    return "is of store partition " + PartitionText(held) + ", not " + PartitionText({partition, spec.partitions});
  }
  if (std::string why = ValidateAgainst(c, table, spec.game_hash); !why.empty()) return why;
  if (std::string why = RefuseRunConfig(c, spec.config); !why.empty()) return why;
  if (std::string why = RefusePending(c, spec, partition, table); !why.empty()) return why;
  if (!FollowsRun(spec, partition)) return "";
  // Partition 0 would otherwise rebuild a wrong position from a file of the
  // code before it followed one.
  if (std::string why = MissingRunPosition(c, spec); !why.empty()) return why;
  return ValidatePositions(c, *spec.game);
}

// Building a shard costs about this much per automaton (measured: a 1024-automaton
// shard in about 20 us); async publication waits four times its cost on top of
// the period, so publishing takes at most about a fifth of the store's time and
// a large table does not starve ingest.
constexpr Time kPublishCostPerAutomaton = std::chrono::nanoseconds(20);

// Roster changes within this long of the first are assigned together.
constexpr Time kReassignDelay = std::chrono::milliseconds(20);

}  // namespace

class StoreMachine::Impl {
 public:
  Impl(StoreMachine& self, StoreConfig config)
      : self_(self),
        config_(std::move(config)),
        gate_(config_.run_id != 0 ? config_.run_id : config_.resume ? config_.resume->checkpoint.run_id() : 0,
              config_.expect_game_hash) {}

  void on_input(Time now, const Input& input, Outbox& out) {
    if (finished_) return;
    if (!gate_.spec()) {
      if (!gate_.admit(input)) return;
      begin(now, out);
      gate_.replay([&](const Input& held) { on_input(now, held, out); });
      return;
    }
    if (const auto* cost = std::get_if<WriteCost>(&input)) {
      if (cost->topic == Topic::kShard) space_publication(cost->spent);
      return;
    }
    if (const auto* batch = SampleOf<wire::ReinforcementBatch>(input)) {
      take_batch(now, *batch);
      last_batch_ = now;
    } else if (const auto* stats = SampleOf<wire::StoreStats>(input)) {
      take_peer_stats(*stats);
    } else if (const auto* shard = SampleOf<wire::AutomatonShard>(input)) {
      // Partitioned: another partition's part of the table (one's own is
      // applied to the view as it is published).
      if (view_ && shard->shard() < NumShards(spec()) &&
          map_->owner_of_shard(shard->shard()) != config_.partition) {
        view_->apply(*shard);
      }
    } else if (const auto* tick = SampleOf<wire::Tick>(input)) {
      take_tick(*tick);
    } else if (const auto* transition = SampleOf<wire::Transition>(input)) {
      take_transition(*transition);
    } else if (const auto* beat = SampleOf<wire::WalkerHeartbeat>(input)) {
      take_heartbeat(now, *beat);
    } else if (const auto* gone = std::get_if<InstanceGone>(&input)) {
      if (gone->topic == Topic::kHeartbeat && roster_->lost(gone->key)) reassign(now);
    } else if (const auto* report = SampleOf<wire::EpisodeReport>(input)) {
      if (barrier() && follows_run() && report->run_id() == spec().run_id) position_->take_report(*report);
      if (IsFinalReport(spec(), *report) && !final_seen_) {
        final_seen_ = true;
        drain_since_ = now;
      }
    }
    advance(now, out);
  }

  void on_timer(Time now, Outbox& out) {
    if (finished_ || !table_) return;
    if (roster_->expire(AsTimePoint(now))) reassign(now);
    advance(now, out);
  }

  Time next_timer() const {
    if (finished_ || !table_) return kNever;
    Time next = std::min(last_stats_ + config_.stats_period, reassign_at_);
    next = std::min(next, now_ + config_.walker_timeout / 4);
    if (spec().mode == RunMode::kAsync) {
      next = std::min(next, next_publish_);
      // The agents' updates of a new step are in: they wait for that shard.
      if (agent_steps_ > published_agent_steps_) next = std::min(next, next_prompt_publish_);
      if (!held_.empty()) next = std::min(next, held_.front().since + config_.walker_lag_wait);
      if (final_seen_) next = std::min(next, drain_deadline());
      if (schedule_) next = std::min(next, now_ + std::chrono::milliseconds(100));
    } else if (collector_->step() == stalled_step_) {
      next = std::min(next, stalled_since_ + kStallNotice);
    }
    return next;
  }

  bool finished() const { return finished_; }
  const RunSpec* spec_or_null() const { return gate_.spec(); }
  const ProbabilityTable* table() const { return table_ ? &*table_ : nullptr; }
  const StoreCounters& counters() const { return counters_; }
  std::size_t walkers_live() const { return roster_ ? roster_->live().size() : 0; }

 private:
  const RunSpec& spec() const { return *gate_.spec(); }
  bool lockstep() const { return spec().mode == RunMode::kLockstep; }
  bool follows_run() const { return FollowsRun(spec(), config_.partition); }
  bool follows_position() const { return schedule_ && follows_run(); }
  // The step the checkpoint schedule counts.
  std::uint64_t run_step() const {
    if (follows_run()) return position_->step();
    return lockstep() ? collector_->step() : 0;
  }

  void begin(Time now, Outbox& out) {
    now_ = now;
    if (spec().partitions != config_.partitions) {
      throw UsageError("GameSpec: run " + std::to_string(spec().run_id) + " splits the table over " +
                       std::to_string(spec().partitions) + " store partition(s), not the " +
                       std::to_string(config_.partitions) + " of --partition " +
                       PartitionText({config_.partition, config_.partitions}));
    }
    seat_ = SeatOf(spec(), config_.partition);
    map_.emplace(spec());
    table_.emplace(*spec().game);
    layout_.emplace(spec());
    if (barrier()) view_.emplace(spec());  // lockstep: what cover_unwalked computes from
    peer_ready_.assign(spec().partitions, 0);
    peer_seen_.assign(spec().partitions, 0);
    collector_.emplace(spec(), seat_, *layout_, *table_);
    params_.emplace(spec());
    position_.emplace(spec());
    changed_.assign(NumShards(spec()), 0);
    agent_next_step_.assign(static_cast<std::size_t>(spec().game->num_agents()), 0);
    group_partition_.resize(layout_->num_groups());
    int own_groups = 0;
    for (int g = 0; g < layout_->num_groups(); ++g) {
      group_partition_[g] = map_->owner(static_cast<std::uint32_t>(table_->automaton(layout_->position(g), 0)));
      if (group_partition_[g] == config_.partition) ++own_groups;
    }
    // A sweep skips the group on the real agents' state.
    if (spec().dummy_groups > 0 && own_groups > 1) {
      sweep_updates_ = static_cast<std::uint64_t>(own_groups - 1) *
                       static_cast<std::uint64_t>(spec().game->num_agents());
    }
    roster_.emplace(std::chrono::duration_cast<std::chrono::milliseconds>(config_.walker_timeout));
    if (config_.checkpoint) {
      const std::int64_t steps =
          config_.checkpoint_every_steps >= 0 ? config_.checkpoint_every_steps : (lockstep() ? 1 : 0);
      const double seconds =
          config_.checkpoint_every_seconds >= 0 ? config_.checkpoint_every_seconds : (lockstep() ? 0.0 : 1.0);
      schedule_.emplace(static_cast<std::uint64_t>(steps), seconds, AsTimePoint(now));
    }
    if (config_.resume) resume(now, config_.resume->checkpoint, out);
    // A fresh run's first checkpoint: a referee restarted before step 0 is
    // applied finds the run to continue. A resumed store that logs steps
    // starts its log afresh over the state it replayed, so its records always
    // follow the checkpoint beside them (even one resumed from the backup).
    if (schedule_ && (!resumed_ || logs_steps())) checkpoint(now, out);
    // A partition resumed with a pending step may have published the version
    // after it before it died: it publishes once it knows whether the others
    // are ready for that version (then it applies the step first).
    awaiting_peers_ = barrier() && ready_ > version_;
    if (!awaiting_peers_) publish_all(version_, out);
    if (barrier()) publish_stats(now, out);  // the other partitions learn where it stands
    write_assignments(out);
    last_stats_ = now;
    next_publish_ = now;
  }

  void resume(Time now, const proto::StoreCheckpoint& c, Outbox& out) {
    if (std::string why = RefuseForRun(c, spec(), config_.partition, *table_); !why.empty()) {
      throw UsageError("checkpoint: " + why + "; refusing to start over it");
    }
    RestoreTable(c, *table_);
    counters_ = CountersFromProto(c.counters());
    epoch_ = c.assignment_epoch();
    if (follows_run()) {
      position_->restore(c, self_.resumed_episodes(c));
      logged_ = position_->finished().size();
    }
    version_ = c.version();
    if (lockstep()) collector_->resume_at(c.version());
    if (!lockstep()) restore_agent_progress(c);
    if (barrier() && c.has_pending()) restore_pending(c.pending());
    covered_step_ = ~0ull;
    if (schedule_) schedule_->mark(run_step(), AsTimePoint(now));
    resumed_ = true;
    out.log("resumed run " + std::to_string(spec().run_id) + " at version " + std::to_string(version_) +
            (follows_run() ? " (" + (barrier() ? "partition " + PartitionText({0, spec().partitions}) + ", " : std::string()) +
                                 "step " + std::to_string(position_->step()) + ", episode " +
                                 std::to_string(position_->episode()) + ", table " + table_->sha256().substr(0, 12) + ")"
                           : " (partition " + PartitionText({config_.partition, spec().partitions}) + ")"));
  }

  // --- inputs -------------------------------------------------------------

  void take_batch(Time now, const wire::ReinforcementBatch& batch) {
    if (lockstep()) {
      collector_->on_batch(batch, counters_);
      return;
    }
    if (batch.run_id() == spec().run_id && batch.game_hash() == spec().game_hash && !self_.fresh_batch(batch)) {
      ++counters_.batches;
      counters_.duplicates += batch.reinforcements().size();
      return;
    }
    if (walkers_behind(batch)) {
      ++counters_.walker_waits;
      held_.push_back(HeldBatch{batch, now});
      return;
    }
    apply_async(batch);
  }

  void apply_async(const wire::ReinforcementBatch& batch) {
    const std::uint64_t applied = ApplyBatch(spec(), seat_, batch, *table_, counters_, changed_);
    if (applied == 0) return;
    if (batch.role() == wire::SOURCE_ROLE_WALKER) walker_applied_ += applied;
    note_agent_batch(batch);
  }

  // --- async: the walkers' dummy work keeps pace with the agents' steps ---
  //
  // The walkers' sweeps this partition's table holds, counted from the
  // updates applied: one sweep of every dummy group is one step's dummy work
  // at the walkers' pace (walker_pace sweeps per step). Counted from the
  // agents' progress when the roster last changed (reassign), since a walker joining
  // mid-run starts at the current step and the groups of a lost one go
  // unswept until they are reassigned (the walkers' pace cap never lets them
  // make up a sweep they missed); and from where a held batch stopped
  // waiting, for the same reason.
  std::uint64_t walker_sweeps() const {
    const double sweeps = static_cast<double>(walker_applied_ - sweeps_from_applied_) /
                          (static_cast<double>(sweep_updates_) * config_.walker_pace);
    return sweeps_from_step_ + static_cast<std::uint64_t>(sweeps);
  }

  bool short_of_sweeps(std::uint64_t step) const {
    return step + 1 > walker_sweeps() + static_cast<std::uint64_t>(config_.max_walker_lag);
  }

  // An agent's batch of step t goes in once the table holds the walkers'
  // sweeps of the steps before t - max_walker_lag + 1; while it waits, so do
  // the agents (at --max-staleness 0, for their own update), so a walker
  // that cannot keep up slows the steps instead of missing their dummy work.
  bool walkers_behind(const wire::ReinforcementBatch& batch) const {
    if (!walker_paced() || batch.role() != wire::SOURCE_ROLE_AGENT) return false;
    return !held_.empty() || short_of_sweeps(batch.step());  // held ones first: arrival order
  }

  void count_sweeps_from(std::uint64_t step) {
    sweeps_from_applied_ = walker_applied_;
    sweeps_from_step_ = step;
  }

  bool walker_paced() const {
    return config_.max_walker_lag >= 0 && config_.walker_pace > 0 && sweep_updates_ > 0 &&
           roster_->size() > 0;
  }

  // Held batches go in once the walkers have caught up, or after
  // walker_lag_wait (a walker that is alive but stuck), or when no walker is
  // left or the run ends.
  void release_held(Time now, Outbox& out) {
    while (!held_.empty()) {
      const HeldBatch& front = held_.front();
      const bool waited_out = now - front.since >= config_.walker_lag_wait;
      if (walker_paced() && !final_seen_ && !waited_out && short_of_sweeps(front.batch.step()))
        break;
      if (walker_paced() && waited_out) {
        ++counters_.walker_wait_timeouts;
        log_wait_ran_out(front.batch.step(), out);
        const auto lag = static_cast<std::uint64_t>(config_.max_walker_lag);
        count_sweeps_from(front.batch.step() + 1 > lag ? front.batch.step() + 1 - lag : 0);
      }
      apply_async(front.batch);
      held_.pop_front();
    }
  }

  // Each wait that runs out stalls the agents for walker_lag_wait: said at the
  // 1st, 10th, 100th, ... with what to change when it keeps happening.
  void log_wait_ran_out(std::uint64_t step, Outbox& out) const {
    std::uint64_t count = counters_.walker_wait_timeouts;
    while (count % 10 == 0) count /= 10;
    if (count != 1) return;
    out.log(
        "an agent's update of step " + std::to_string(step) + " waited " +
        WalkerLagWaitText(config_.walker_lag_wait) + " for the walkers' dummy work (" +
        std::to_string(counters_.walker_wait_timeouts) +
        (counters_.walker_wait_timeouts == 1 ? " such wait" : " such waits") +
        " so far): the walkers sweep slower than --walker-pace " +
        ShortestText(config_.walker_pace) +
        " per step or are stuck; if they run a lower --sweeps-per-step, give the store the same "
        "--walker-pace");
  }

  // Async: the agents' progress, for agents acting on tables that hold their
  // own updates (real_agent's staleness bound): the lowest over the agents of
  // (last step applied + 1). Only a batch typed as an agent's counts.
  void note_agent_batch(const wire::ReinforcementBatch& batch) {
    if (batch.role() != wire::SOURCE_ROLE_AGENT || batch.agent() >= static_cast<std::uint32_t>(spec().game->num_agents())) {
      return;
    }
    std::uint64_t& next = agent_next_step_[batch.agent()];
    next = std::max(next, batch.step() + 1);
    refresh_agent_steps();
  }

  // Once every agent's updates have come (an entry is 0 until then).
  void refresh_agent_steps() {
    const std::uint64_t lowest = *std::min_element(agent_next_step_.begin(), agent_next_step_.end());
    agent_steps_ = std::max(agent_steps_, lowest);
  }

  // Async: the agents' progress as the checkpoint's table holds it, so the
  // shards tell the agents which of their own updates are in (an agent
  // would otherwise apply them again over them) and agent_steps goes on.
  void restore_agent_progress(const proto::StoreCheckpoint& c) {
    if (c.agent_next_steps_size() != spec().game->num_agents()) return;  // an older file
    agent_next_step_.assign(c.agent_next_steps().begin(), c.agent_next_steps().end());
    refresh_agent_steps();
  }

  void take_tick(const wire::Tick& tick) {
    if (tick.run_id() != spec().run_id) return;
    if (lockstep()) {
      // The referee announces step t + 1 before step t is applied.
      if (tick.step() > collector_->step()) next_ticks_[tick.step()] = tick;
      collector_->on_tick(tick);
    }
    if (follows_position() && tick.step() >= position_->step()) ticks_of_[tick.step()] = tick;
  }

  void take_transition(const wire::Transition& t) {
    if (!follows_position() || t.run_id() != spec().run_id || t.step() < position_->step()) return;
    try {
      FromTransition(spec(), t);  // checked here: the position must never trip over it
    } catch (const UsageError&) {
      ++counters_.malformed_batch;
      return;
    }
    transitions_of_[t.step()] = t;
  }

  void take_heartbeat(Time now, const wire::WalkerHeartbeat& beat) {
    if (beat.run_id() != spec().run_id) return;
    bool changed = roster_->seen(beat.walker().to_string(), AsTimePoint(now));
    // A restarted store continues the epochs above what walkers hold, or
    // they would ignore its assignments.
    if (beat.assignment_epoch() > epoch_) {
      epoch_ = beat.assignment_epoch();
      changed = true;
    }
    if (changed) reassign(now);
  }

  // --- progress -----------------------------------------------------------

  void advance(Time now, Outbox& out) {
    now_ = now;
    if (reassign_at_ <= now) {
      reassign_at_ = kNever;
      write_assignments(out);
    }
    if (lockstep()) {
      while (!held_back(out) && (cover_unwalked(), apply_lockstep(now, out))) {
      }
      report_wait(now, out);
    } else {
      release_held(now, out);
      follow_async();
      if (schedule_ && schedule_->due(run_step(), AsTimePoint(now))) checkpoint(now, out);
      if (publish_due(now)) publish_changed(now, out);
    }
    if (now - last_stats_ >= config_.stats_period) publish_stats(now, out);
    // A partition restarted with the run's last step pending (the final
    // report may be in the durable history it reads first) applies it before
    // it finishes.
    if (final_seen_ && (lockstep() ? ready_ <= version_ : now >= drain_deadline())) finish(now, out);
  }

  // Step t is applied once all its updates are in and, when checkpointing,
  // its transition too (the position after it depends on it); the checkpoint
  // of version t + 1 is written before anyone sees that version.
  //
  // Over several partitions a step is applied in two phases: once this
  // partition holds all its updates of step t it checkpoints them (the table
  // at t and the held updates) and announces ready_version t + 1 in its
  // StoreStats; it applies and publishes version t + 1 once every partition
  // is ready for it. So no partition's shards pass version t while another
  // still needs step t's updates, computed from version t, and a restarted
  // partition has what it announced.
  bool apply_lockstep(Time now, Outbox& out) {
    if (!collector_->complete()) return false;
    const std::uint64_t step = collector_->step();
    const auto transition = transitions_of_.find(step);
    if (follows_position() && transition == transitions_of_.end()) return false;
    if (barrier()) {
      if (ready_ < step + 1) {
        // Partition 0's checkpoint holds no episode without the referee's
        // figures: the report of an episode that ended at step t - 1 comes
        // once every partition applied it, before step t can be applied.
        if (follows_position() && !position_->all_complete()) return false;
        announce_ready(now, out);
      }
      if (lowest_ready() < step + 1) return false;
    }
    const wire::Tick tick = *collector_->tick();
    if (!collector_->try_apply(*table_, counters_)) return false;
    version_ = collector_->step();
    if (follows_position()) {
      position_->on_applied(tick, transition->second, *layout_, *table_);
      forget_before(collector_->step());
    }
    if (!barrier() && schedule_ && schedule_->due(collector_->step(), AsTimePoint(now))) {
      checkpoint(now, out, /*last=*/false, /*may_log=*/logs_steps());
    }
    publish_all(collector_->step(), out);
    next_ticks_.erase(next_ticks_.begin(), next_ticks_.lower_bound(collector_->step()));
    if (const auto next = next_ticks_.find(collector_->step()); next != next_ticks_.end()) {
      collector_->on_tick(next->second);
    }
    return true;
  }

  // Lockstep: with no walker live, the current step's acting dummy groups
  // (of this partition's states) are computed here, from the table at the
  // step's start: the store's own, or, partitioned, its view of the whole
  // table once every shard of that version is in. Walkers that join later
  // send the same updates: harmless duplicates.
  void cover_unwalked() {
    if (roster_->size() > 0 || !collector_->has_tick() || covered_step_ == collector_->step()) return;
    if (view_ && !view_->at_version(collector_->step())) return;
    const wire::Tick& tick = *collector_->tick();
    covered_step_ = collector_->step();
    std::vector<int> acting = layout_->acting(tick.old_state(), tick.dummies_act());
    if (view_) std::erase_if(acting, [&](int g) { return group_partition_[g] != config_.partition; });
    own_.clear();
    DummyUpdates(spec(), view_ ? view_->table() : *table_, *layout_, params_->at(tick.episode()),
                 tick.step(), acting, own_);
    counters_.own_dummy_updates += collector_->hold_computed(own_);
  }

  // A stalled step: what it waits for (a walker's or an agent's updates, the
  // tick, or the transition the checkpoint needs).
  void report_wait(Time now, Outbox& out) {
    if (collector_->step() != stalled_step_) {
      stalled_step_ = collector_->step();
      stalled_since_ = now;
    }
    if (!stall_.due(collector_->step(), AsTimePoint(now))) return;
    std::string what;
    if (!collector_->has_tick()) {
      what = "the referee's tick";
    } else {
      what = std::to_string(collector_->expected() - collector_->held_expected()) + " of " +
             std::to_string(collector_->expected()) + " updates";
      if (follows_position() && collector_->complete()) {
        what += transitions_of_.count(collector_->step()) == 0
                    ? " (all held) and the step's transition"
                    : " (all held) and the referee's report of episode " + std::to_string(position_->complete());
      }
      if (view_ && roster_->size() == 0 && !view_->at_version(collector_->step())) {
        what += ", the other partitions' table at version " + std::to_string(collector_->step()) + " (view " +
                view_->describe() + ")";
      }
    }
    out.log("step " + std::to_string(collector_->step()) + ": waiting for " + what + "; " +
            std::to_string(roster_->live().size()) + " walker(s) live, assignment epoch " + std::to_string(epoch_));
  }

  // Async: the position follows the referee's steps as their transitions
  // arrive. Both topics are delivered in order, so a held Tick or Transition
  // past the position means the one at the position is gone for good: the
  // position jumps to the next held Tick rather than wait for ever (and hold
  // every later step meanwhile).
  void follow_async() {
    if (!follows_position()) return;
    for (;;) {
      const auto tick = ticks_of_.find(position_->step());
      const auto t = transitions_of_.find(position_->step());
      if (tick != ticks_of_.end() && t != transitions_of_.end()) {
        position_->on_applied(tick->second, t->second, *layout_, *table_);
        forget_before(position_->step());
        continue;
      }
      const bool tick_lost = tick == ticks_of_.end() && !ticks_of_.empty();
      const bool transition_lost = t == transitions_of_.end() && !transitions_of_.empty() &&
                                   transitions_of_.begin()->first > position_->step();
      if (!tick_lost && !transition_lost) break;
      const auto next = ticks_of_.upper_bound(position_->step());
      if (next == ticks_of_.end()) break;
      const std::uint64_t from = position_->step();
      const std::uint64_t skipped = position_->skip_to(next->second);
      forget_before(position_->step());
      if (skipped_steps_ == 0) {  // said once; the summary has the total
        log_.push_back("steps " + std::to_string(from) + ".." + std::to_string(from + skipped - 1) +
                       " never reached the store; its run position goes on at step " +
                       std::to_string(position_->step()));
      }
      skipped_steps_ += skipped;
    }
  }

  void forget_before(std::uint64_t step) {
    ticks_of_.erase(ticks_of_.begin(), ticks_of_.lower_bound(step));
    transitions_of_.erase(transitions_of_.begin(), transitions_of_.lower_bound(step));
  }

  Time drain_deadline() const {
    // Async end: apply what is still in flight (the agents' last updates, the
    // walkers' last batches) until 300 ms pass without a batch, 10 s at most.
    return std::min(std::max(last_batch_, drain_since_) + std::chrono::milliseconds(300),
                    drain_since_ + std::chrono::seconds(10));
  }

  void finish(Time now, Outbox& out) {
    if (!lockstep()) publish_all(kFinalVersion, out);
    if (schedule_) checkpoint(now, out, /*last=*/true);
    publish_stats(now, out);
    for (std::string& line : log_) out.log(std::move(line));
    log_.clear();
    out.log("run " + std::to_string(spec().run_id) + ": applied " +
            std::to_string(counters_.applied) + " updates in " + std::to_string(counters_.batches) +
            " batches, rejected " + std::to_string(counters_.rejected()) + ", duplicates " +
            std::to_string(counters_.duplicates) + ", conflicts " +
            std::to_string(counters_.conflicts) + ", checkpoints " +
            std::to_string(checkpoints_ - steps_logged_) +
            (steps_logged_ > 0 ? " and " + std::to_string(steps_logged_) + " logged steps" : "") +
            (resumed_ ? ", resumed" : "") +
            (skipped_steps_ > 0 ? ", position skipped " + std::to_string(skipped_steps_) + " steps"
                                : ""));
    finished_ = true;
  }

  // --- partitions (lockstep) ------------------------------------------------

  bool barrier() const { return lockstep() && spec().partitions > 1; }

  void take_peer_stats(const wire::StoreStats& stats) {
    if (!barrier() || stats.run_id() != spec().run_id) return;
    const auto q = static_cast<std::size_t>(stats.partition());
    if (q >= peer_ready_.size() || q == static_cast<std::size_t>(config_.partition)) return;
    peer_ready_[q] = std::max(peer_ready_[q], stats.ready_version());
    peer_seen_[q] = 1;
  }

  // A resumed partition with a pending step: once every other partition has
  // said where it stands, it either applies the step (all are ready for the
  // next version) or publishes the version it holds.
  bool held_back(Outbox& out) {
    if (!awaiting_peers_) return false;
    for (std::size_t q = 0; q < peer_seen_.size(); ++q) {
      if (q != static_cast<std::size_t>(config_.partition) && !peer_seen_[q]) return true;
    }
    awaiting_peers_ = false;
    if (lowest_ready() < ready_) publish_all(version_, out);
    return false;
  }

  std::uint64_t lowest_ready() const {
    std::uint64_t low = ready_;
    for (std::size_t q = 0; q < peer_ready_.size(); ++q) {
      if (q != static_cast<std::size_t>(config_.partition)) low = std::min(low, peer_ready_[q]);
    }
    return low;
  }

  // Every update of the current step is held: made durable, then announced.
  void announce_ready(Time now, Outbox& out) {
    if (schedule_) checkpoint(now, out);
    ready_ = collector_->step() + 1;
    publish_stats(now, out);
  }

  void restore_pending(const proto::PendingStep& p) {
    collector_->on_tick(PendingTick(spec().run_id, p));
    // Partition 0 advances its position by the kept Transition: the referee
    // that sent it may be past that step, or gone.
    if (follows_position() && p.has_transition()) transitions_of_[p.step()] = PendingTransition(spec().run_id, p);
    std::vector<PendingUpdate> held;
    for (int i = 0; i < p.automata_size(); ++i) {
      held.push_back({static_cast<AutomatonId>(p.automata(i)), static_cast<int>(p.actions(i)), p.betas(i)});
    }
    collector_->hold_computed(held);
    if (!collector_->complete()) {
      throw UsageError("checkpoint: pending step " + std::to_string(p.step()) + " holds " +
                       std::to_string(collector_->held_expected()) + " of the " + std::to_string(collector_->expected()) +
                       " updates partition " + PartitionText({config_.partition, spec().partitions}) +
                       " applies in that step; refusing to start over it");
    }
    ready_ = p.step() + 1;
  }

  void fill_pending(proto::StoreCheckpoint& c) {
    if (!barrier() || !collector_->complete()) return;
    proto::PendingStep& p = *c.mutable_pending();
    const wire::Tick& tick = *collector_->tick();
    p.set_step(collector_->step());
    p.set_episode(tick.episode());
    p.set_episode_step(tick.episode_step());
    p.set_old_state(tick.old_state());
    p.set_dummies_act(tick.dummies_act());
    for (const PendingUpdate& u : collector_->held_updates()) {
      p.add_automata(static_cast<std::uint32_t>(u.automaton));
      p.add_actions(static_cast<std::uint32_t>(u.action));
      p.add_betas(u.beta);
    }
    // Partition 0 announces a step only with its transition in (apply_lockstep).
    const auto transition = transitions_of_.find(collector_->step());
    if (follows_position() && transition != transitions_of_.end()) KeepTransition(transition->second, p);
  }

  // --- outputs ------------------------------------------------------------

  // Lockstep over one partition with full checkpoints spaced out: the steps
  // between them are logged (common/persistence/step_log.hpp).
  bool logs_steps() const {
    return lockstep() && !barrier() && schedule_ && config_.full_checkpoint_every_steps > 1;
  }

  // `may_log`: a step just applied (the collector's last_applied()): unless a
  // full checkpoint is due, only its StepRecord is written.
  void checkpoint(Time now, Outbox& out, bool last = false, bool may_log = false) {
    const bool sync = last || config_.checkpoint_sync_seconds <= 0 ||
                      !synced_once_ || Seconds(now - last_sync_) >= config_.checkpoint_sync_seconds;
    const std::uint64_t values = may_log ? changed_values() : 0;
    const bool full =
        !may_log ||
        since_full_ + 1 >= static_cast<std::uint64_t>(config_.full_checkpoint_every_steps) ||
        logged_values_ + values > static_cast<std::uint64_t>(config_.step_log_max_values);
    since_full_ = full ? 0 : since_full_ + 1;
    logged_values_ = full ? 0 : logged_values_ + values;
    CheckpointWrite write;
    if (full) {
      write.checkpoint = CheckpointFromTable(*table_, spec().game_hash);
    } else {
      // What changes from step to step; the run's constants come from the
      // full checkpoint the record is replayed over (step_log.hpp).
      write.step.emplace();
      write.step->mutable_header()->set_old_state(kNoState);
      log_changed(*write.step);
    }
    proto::StoreCheckpoint& c = full ? write.checkpoint : *write.step->mutable_header();
    c.set_run_id(spec().run_id);
    if (full) {
      c.set_algorithm(spec().config.algorithm);
      c.set_seed(spec().seed);
      WriteRunConfig(spec().config, c);
      c.set_partition(static_cast<std::uint32_t>(config_.partition));
      c.set_partitions(static_cast<std::uint32_t>(spec().partitions));
    }
    c.set_version(lockstep() ? collector_->step() : counters_.applied);
    if (follows_run()) {
      position_->fill(c);
      const auto& finished = position_->finished();
      for (std::size_t i = logged_; i < position_->complete(); ++i) write.append.push_back(finished[i]);
      logged_ = position_->complete();
      fill_pending(c);
    } else {
      c.set_old_state(-1);
      c.set_step(run_step());
      fill_pending(c);
    }
    for (int g = 0; g < layout_->num_groups(); ++g) c.add_dummy_positions(layout_->position(g));
    if (!lockstep()) c.mutable_agent_next_steps()->Add(agent_next_step_.begin(), agent_next_step_.end());
    *c.mutable_counters() = CountersToProto(counters_);
    c.set_assignment_epoch(epoch_);
    write.sync = sync;
    out.effects.emplace_back(std::move(write));
    if (sync) {
      last_sync_ = now;
      synced_once_ = true;
    }
    schedule_->mark(run_step(), AsTimePoint(now));
    ++checkpoints_;
    steps_logged_ += full ? 0 : 1;
  }

  // How many probabilities the step just applied changed (its record's values).
  std::uint64_t changed_values() const {
    std::uint64_t values = 0;
    for (const PendingUpdate& u : collector_->last_applied())
      values += static_cast<std::uint64_t>(table_->num_actions(u.automaton));
    return values;
  }

  // The probabilities of the automata the step just applied changed, in its
  // apply order.
  void log_changed(proto::StepRecord& record) {
    const std::span<const double> values = table_->values();
    for (const PendingUpdate& u : collector_->last_applied()) {
      const AutomatonId a = u.automaton;
      const auto first = static_cast<std::size_t>(table_->offsets()[a]);
      const auto count = static_cast<std::size_t>(table_->num_actions(a));
      record.add_changed_first(static_cast<std::uint32_t>(first));
      record.add_changed_count(static_cast<std::uint32_t>(count));
      record.mutable_changed_values()->Add(values.begin() + first, values.begin() + first + count);
    }
  }

  void publish_all(std::uint64_t version, Outbox& out) {
    version_ = version;
    const std::uint64_t agent_steps = lockstep() ? version : agent_steps_;
    const ShardSpan own = map_->shards(config_.partition);
    for (std::uint32_t s = own.first; s < own.end; ++s) {
      publish_shard(shard_of(s, version, agent_steps), out);
      changed_[s] = 0;
    }
    published_agent_steps_ = agent_steps_;
  }

  // Shard `s` of the table; async: with each agent's progress on this
  // partition, so an agent can tell which of its own updates it holds.
  wire::AutomatonShard shard_of(std::uint32_t s, std::uint64_t version,
                                std::uint64_t agent_steps) const {
    wire::AutomatonShard shard = MakeShard(spec(), *table_, s, version, agent_steps);
    if (!lockstep()) shard.agent_next_steps(agent_next_step_);
    return shard;
  }

  void publish_shard(wire::AutomatonShard shard, Outbox& out) {
    if (view_) view_->apply(shard);
    out.publish(std::move(shard));
  }

  // Async publication is due every publish_period, and at once when the
  // agents' updates of a new step are in (they wait for them, with a bound)
  // as long as the share of time publishing takes allows.
  bool publish_due(Time now) const {
    if (now >= next_publish_) return true;
    return agent_steps_ > published_agent_steps_ && now >= next_prompt_publish_;
  }

  void publish_changed(Time now, Outbox& out) {
    version_ = counters_.applied;
    std::int64_t automata = 0;
    const ShardSpan own = map_->shards(config_.partition);
    for (std::uint32_t s = own.first; s < own.end; ++s) {
      if (!changed_[s]) continue;
      publish_shard(shard_of(s, version_, agent_steps_), out);
      automata += spec().shard_size;
      changed_[s] = 0;
    }
    published_agent_steps_ = agent_steps_;
    published_at_ = now;
    const Time cost = kPublishCostPerAutomaton * automata;
    next_publish_ = now + config_.publish_period + 4 * cost;
    next_prompt_publish_ = now + 4 * cost;
  }

  // The host's measure of what writing the last publication cost (serialising
  // and sending, beyond building the shards): the next one waits four times that
  // too, so that publishing stays at most about a fifth of the store's time
  // however large the table and however many readers it has.
  void space_publication(Time spent) {
    if (spec().mode != RunMode::kAsync) return;
    next_publish_ = std::max(next_publish_, published_at_ + config_.publish_period + 4 * spent);
    next_prompt_publish_ = std::max(next_prompt_publish_, published_at_ + 4 * spent);
  }

  void publish_stats(Time now, Outbox& out) {
    const double dt = Seconds(now - last_stats_);
    const double rate = dt > 0 ? static_cast<double>(counters_.applied - applied_at_stats_) / dt : 0;
    wire::StoreStats stats = ToStoreStats(spec(), config_.partition, counters_, version_, rate);
    if (barrier()) stats.ready_version(ready_);
    out.publish(std::move(stats));
    last_stats_ = now;
    applied_at_stats_ = counters_.applied;
  }

  // The roster changed: the walkers are assigned again kReassignDelay later,
  // once for all the changes in that time (walkers starting together would
  // otherwise cost a reassignment of every walker each, every walker reading
  // them all: cubic in the walker count). Partition 0 assigns every walker;
  // the others only watch the roster (a live walker means the dummy groups
  // are computed).
  void reassign(Time now) {
    if (!lockstep()) count_sweeps_from(agent_steps_);
    if (config_.partition != 0) return;
    reassign_at_ = std::min(reassign_at_, now + kReassignDelay);
  }

  void write_assignments(Outbox& out) {
    if (config_.partition != 0) return;
    ++epoch_;
    const std::map<std::string, std::vector<int>> next =
        AssignGroups(group_partition_, spec().partitions, roster_->live());
    for (const auto& [walker, groups] : assigned_) {
      if (next.count(walker) == 0) write_assignment(walker, {}, out);
    }
    for (const auto& [walker, groups] : next) write_assignment(walker, groups, out);
    assigned_ = next;
    if (config_.verbose) out.log("epoch " + std::to_string(epoch_) + ": " + std::to_string(next.size()) + " walker(s)");
  }

  void write_assignment(const std::string& walker, const std::vector<int>& groups, Outbox& out) {
    wire::WalkerAssignment a;
    a.walker(walker);
    a.run_id(spec().run_id);
    a.epoch(epoch_);
    for (int g : groups) a.dummy_states().push_back(layout_->position(g));
    out.publish(std::move(a));
  }

  StoreMachine& self_;
  StoreConfig config_;
  SpecGate gate_;
  StoreSeat seat_;
  std::optional<PartitionMap> map_;
  std::optional<TableReplica> view_;      // partitioned: the whole table, at whole versions
  std::vector<int> group_partition_;      // per dummy group: the partition of its state
  std::uint64_t ready_ = 0;               // barrier: the version this partition is ready for
  std::vector<std::uint64_t> peer_ready_; // ... and the others', from their StoreStats
  std::vector<std::uint8_t> peer_seen_;   // ... once heard from
  bool awaiting_peers_ = false;           // resumed with a pending step, nothing published yet
  Time reassign_at_ = kNever;             // partition 0: when the roster's changes are assigned
  std::optional<ProbabilityTable> table_;
  std::optional<DummyLayout> layout_;
  std::optional<LockstepCollector> collector_;
  std::optional<RunPosition> position_;
  std::optional<CheckpointSchedule> schedule_;
  std::optional<WalkerRoster> roster_;
  std::optional<EpisodeParams> params_;
  std::vector<PendingUpdate> own_;       // lockstep: the updates cover_unwalked computed
  std::uint64_t covered_step_ = ~0ull;   // ... and the step they are of
  StoreCounters counters_;
  std::vector<std::uint8_t> changed_;
  std::uint64_t since_full_ = 0;  // steps logged since the last full checkpoint
  std::uint64_t logged_values_ = 0;  // ... and the probabilities their records hold
  std::uint64_t steps_logged_ = 0;  // of checkpoints_, the step records
  std::map<std::uint64_t, wire::Tick> ticks_of_;
  std::map<std::uint64_t, wire::Tick> next_ticks_;  // lockstep: announced ahead of the collected step
  std::map<std::uint64_t, wire::Transition> transitions_of_;
  std::map<std::string, std::vector<int>> assigned_;
  // Async: per real agent, (its last step applied here) + 1, 0 for none yet
  // (AutomatonShard.agent_next_steps).
  std::vector<std::uint64_t> agent_next_step_;
  struct HeldBatch {
    wire::ReinforcementBatch batch;
    Time since;
  };
  std::deque<HeldBatch> held_;             // async: agents' batches waiting for the walkers
  std::uint64_t sweep_updates_ = 0;        // this partition's updates in one sweep of every group
  std::uint64_t walker_applied_ = 0;       // walkers' updates applied
  std::uint64_t sweeps_from_applied_ = 0;  // ... when the sweeps were last counted from
  std::uint64_t sweeps_from_step_ = 0;     // ... this step
  std::uint64_t agent_steps_ = 0;
  std::uint64_t published_agent_steps_ = 0;
  std::uint64_t epoch_ = 0;
  std::uint64_t version_ = 0;
  std::size_t logged_ = 0;  // finished episodes already in the episode log
  std::uint64_t checkpoints_ = 0;
  std::uint64_t skipped_steps_ = 0;
  std::uint64_t applied_at_stats_ = 0;
  bool resumed_ = false;
  bool final_seen_ = false;
  bool finished_ = false;
  bool synced_once_ = false;
  Time now_{};
  Time last_sync_{};
  Time last_stats_{};
  Time next_publish_{};
  Time next_prompt_publish_{};
  Time published_at_{};
  Time last_batch_{};
  Time drain_since_{};
  std::uint64_t stalled_step_ = ~0ull;
  Time stalled_since_{};
  StallNotice stall_;
  std::vector<std::string> log_;
};

StoreMachine::StoreMachine(StoreConfig config) : impl_(std::make_unique<Impl>(*this, std::move(config))) {}
StoreMachine::~StoreMachine() = default;
void StoreMachine::start(Time, Outbox&) {}
void StoreMachine::on_input(Time now, const Input& input, Outbox& out) {
  ForEachUnfolded(input, [&](const Input& in) { impl_->on_input(now, in, out); });
}
void StoreMachine::on_timer(Time now, Outbox& out) { impl_->on_timer(now, out); }
Time StoreMachine::next_timer() const { return impl_->next_timer(); }
bool StoreMachine::finished() const { return impl_->finished(); }
const RunSpec* StoreMachine::spec() const { return impl_->spec_or_null(); }
const ProbabilityTable* StoreMachine::table() const { return impl_->table(); }
std::uint64_t StoreMachine::updates_applied() const { return impl_->counters().applied; }
const StoreCounters& StoreMachine::counters() const { return impl_->counters(); }
std::uint64_t StoreMachine::updates_rejected() const { return impl_->counters().rejected(); }
std::uint64_t StoreMachine::own_dummy_updates() const { return impl_->counters().own_dummy_updates; }
std::size_t StoreMachine::walkers_live() const { return impl_->walkers_live(); }

bool StoreMachine::fresh_batch(const wire::ReinforcementBatch& batch) {
  // Batches of one source incarnation arrive in order (one reliable stream):
  // one numbered at or below the last applied is a duplicate.
  auto key = std::make_pair(batch.source().to_string(), batch.incarnation());
  const auto [it, added] = last_batch_of_.try_emplace(std::move(key), batch.batch());
  if (added) return true;
  if (batch.batch() <= it->second) return false;
  it->second = batch.batch();
  return true;
}

std::vector<proto::EpisodeRecord> StoreMachine::resumed_episodes(const proto::StoreCheckpoint& checkpoint) {
  return {checkpoint.episodes().begin(), checkpoint.episodes().end()};
}

}  // namespace lamas::protocol
